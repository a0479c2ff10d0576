#!/usr/bin/env bash
# The layering, enforced on #include lines (docs/architecture.md, "Layers"):
#
#   common -> dataset -> sim | vision | learning -> experiments, report -> apps
#
# Usage: tests/layering_test.sh SOURCE_DIR   (ctest `layering_includes`, label unit)
#        tests/layering_test.sh --self-test  (ctest `layering_includes_self_test`: plants one
#                                             violation of each rule in a scratch tree, expects each)
# Fails (exit 1) with one line per violation: FILE:LINE: #include "X": the rule it breaks. The link
# side of the same rules is checked at configure time (cmake/SoftbenchLayering.cmake).
set -euo pipefail

# scan ROOT: prints every violation under ROOT, returns 1 if there is one.
scan() {
  local root=$1 dir
  for dir in common geometry dataset vision learning; do
    if [[ ! -d $root/$dir ]]; then
      echo "layering: $root/$dir: no such folder (wrong SOURCE_DIR?)" >&2
      return 2
    fi
  done
  # Every #include of the four lower layers' sources, as FILE:LINE:TEXT, then the rules on them.
  # (grep's exit 1, nothing found, is no error.)
  (cd "$root" && grep -rnE --include='*.h' --include='*.hpp' --include='*.cc' --include='*.cpp' \
      --include='*.inc' '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]' common geometry dataset vision learning ||
    (($? == 1))) |
  awk '
    {
      # FILE:LINE:TEXT; the included path, leading ./ and ../ dropped (includes are from the repo root).
      split($0, part, ":"); file = part[1]; line = part[2]
      text = substr($0, length(file) + length(line) + 3)
      if (!match(text, /[<"][^>"]+[>"]/)) next
      path = substr(text, RSTART + 1, RLENGTH - 2)
      while (path ~ /^\.\.?\//) sub(/^\.\.?\//, "", path)
      top = path; sub(/\/.*/, "", top)
      layer = file; sub(/\/.*/, "", layer)
      mujoco = (top == "mujoco" || path ~ /(^|\/)mujoco\.h$/)
      rule = ""
      if (layer == "common" && (top ~ /^(geometry|dataset|sim|vision|learning|experiments|report|apps)$/ || mujoco))
        rule = "common/ is the bottom layer: it includes no other softbench folder"
      else if (layer == "geometry" && (top ~ /^(dataset|sim|vision|learning|experiments|report|apps)$/ || mujoco))
        rule = "geometry/ includes common/ only (it is under dataset/ and everything above it)"
      else if (layer != "common" && (top == "sim" || mujoco))
        rule = layer "/ never includes sim/ or MuJoCo headers (it builds and runs without the simulator)"
      else if (layer == "vision" && top == "learning")
        rule = "vision/ never includes learning/ (vision and learning are siblings)"
      else if (layer == "learning" && top == "vision")
        rule = "learning/ never includes vision/ (vision and learning are siblings)"
      else if (layer == "dataset" && top ~ /^(vision|learning)$/)
        rule = "dataset/ never includes sim/, vision/ or learning/ (it is the contract under them)"
      else if (top ~ /^(experiments|report|apps)$/)
        rule = layer "/ never includes " top "/ (a layer above it)"
      if (rule != "") {
        printf "layering: %s:%s: #include %s: %s\n", file, line, substr(text, RSTART, RLENGTH), rule
        bad++
      }
    }
    END { exit bad > 0 }'
}

# A subshell, so that its scratch tree goes with it.
self_test() (
  local tmp out status=0
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp"/{common,geometry,dataset,vision,learning,sim}
  # One clean file per folder, then one violation of each rule (each a different spelling).
  printf '#include "common/error.h"\n#include <opencv2/core.hpp>\n' > "$tmp/vision/ok.cc"
  printf '#include "dataset/dataset.h"\n// #include "sim/scene.h" (a comment)\n' > "$tmp/learning/ok.h"
  printf '#include "sim/scene.h"\n' > "$tmp/vision/a.cc"
  printf '  #  include <mujoco/mujoco.h>\n' > "$tmp/learning/b.h"
  printf '#include "../sim/simulator.h"\n' > "$tmp/dataset/c.cc"
  printf '#include "learning/mlp.h"\n' > "$tmp/vision/d.h"
  printf '#include "vision/polygon.h"\n' > "$tmp/learning/e.cc"
  printf '#include "vision/metrics.h"\n#include "learning/mlp.h"\n' > "$tmp/dataset/f.h"
  printf '#include "dataset/dataset.h"\n' > "$tmp/common/g.h"
  printf '#include "apps/commands.h"\n' > "$tmp/vision/h.cc"
  printf '#include "experiments/regress_run.h"\n' > "$tmp/learning/i.cc"
  printf '#include "common/error.h"\n#include "dataset/dataset.h"\n' > "$tmp/geometry/j.h"
  if out=$(scan "$tmp"); then
    echo "self-test: the scan passed a tree with violations" >&2
    return 1
  fi
  local expected=(
    'vision/a.cc:1: #include "sim/scene.h": vision/ never includes sim/ or MuJoCo'
    'learning/b.h:1: #include <mujoco/mujoco.h>: learning/ never includes sim/ or MuJoCo'
    'dataset/c.cc:1: #include "../sim/simulator.h": dataset/ never includes sim/ or MuJoCo'
    'vision/d.h:1: #include "learning/mlp.h": vision/ never includes learning/'
    'learning/e.cc:1: #include "vision/polygon.h": learning/ never includes vision/'
    'dataset/f.h:1: #include "vision/metrics.h": dataset/ never includes sim/, vision/ or learning/'
    'dataset/f.h:2: #include "learning/mlp.h": dataset/ never includes sim/, vision/ or learning/'
    'common/g.h:1: #include "dataset/dataset.h": common/ is the bottom layer'
    'vision/h.cc:1: #include "apps/commands.h": vision/ never includes apps/'
    'learning/i.cc:1: #include "experiments/regress_run.h": learning/ never includes experiments/'
    'geometry/j.h:2: #include "dataset/dataset.h": geometry/ includes common/ only'
  )
  local e
  for e in "${expected[@]}"; do
    if ! grep -qF "layering: $e" <<< "$out"; then
      echo "self-test: not reported: $e" >&2
      status=1
    fi
  done
  if grep -qE 'ok\.(cc|h)' <<< "$out"; then
    echo "self-test: a clean file was reported:" >&2
    grep -E 'ok\.(cc|h)' <<< "$out" >&2
    status=1
  fi
  if (( $(wc -l <<< "$out") != ${#expected[@]} )); then
    echo "self-test: expected ${#expected[@]} violations, got:" >&2
    echo "$out" >&2
    status=1
  fi
  return $status
)

if [[ ${1:-} == --self-test ]]; then
  self_test && echo "layering self-test: every planted violation reported"
elif [[ $# -eq 1 ]]; then
  scan "$1" && echo "layering: no forbidden #include in common/, geometry/, dataset/, vision/, learning/"
else
  echo "usage: $0 SOURCE_DIR | --self-test" >&2
  exit 2
fi
