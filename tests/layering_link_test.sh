#!/usr/bin/env bash
# ctest layering_links_self_test: configures tests/layering_link_fixture (a link graph breaking each
# rule of cmake/SoftbenchLayering.cmake) and expects the configure to fail naming each violation.
# Usage: tests/layering_link_test.sh CMAKE_COMMAND SOURCE_DIR
set -euo pipefail
cmake=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if out=$("$cmake" -S "$src/tests/layering_link_fixture" -B "$tmp" -DSOFTBENCH_SOURCE_DIR="$src" 2>&1); then
  echo "self-test: the link check passed a graph with violations" >&2
  exit 1
fi
status=0
expected=(
  'softbench_vision -> softbench::helper -> softbench::sim'
  'offending edge: softbench_helper -> softbench::sim'
  'softbench_learning -> /usr/lib/x86_64-linux-gnu/libmujoco.so.2.2.2'
  'softbench_learning -> softbench::vision'
  'rule: learning/ never links vision/'
  'softbench_dataset -> softbench::learning'
  'rule: dataset/ never links sim/, vision/ or learning/'
  'softbench_video_decode -> mujoco::mujoco'
  'softbench_common -> softbench::dataset'
  'rule: common/ is the bottom layer'
  'softbench_learning -> softbench::experiments'
  'rule: dataset/, vision/ and learning/ never link a layer above them'
)
for e in "${expected[@]}"; do
  if ! grep -qF -- "$e" <<< "$out"; then
    echo "self-test: not reported: $e" >&2
    status=1
  fi
done
# The allowed links (report -> sim, report -> vision: nothing guarded reaches report) are not reported.
if grep -qE 'softbench_report ->' <<< "$out"; then
  echo "self-test: an allowed link was reported" >&2
  status=1
fi
if ((status)); then
  echo "$out" >&2
else
  echo "layering link self-test: every planted violation reported"
fi
exit $status
