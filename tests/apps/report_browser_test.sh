#!/usr/bin/env bash
# softbench report opened in a real browser (headless Chromium): the page's own check must find every
# image decoded and no script error, and a screenshot is taken (left in the build tree to look at).
# A copy of the page with one image damaged must be caught, so the check itself is known to work.
# Exit 77 (ctest SKIP_RETURN_CODE) when no Chromium is installed.
# Usage: report_browser_test.sh SOFTBENCH_BINARY SCREENSHOT_PNG
set -euo pipefail
sb=$1
screenshot=$2
browser=
for b in chromium-headless-shell chromium; do
  if command -v "$b" > /dev/null; then browser=$(command -v "$b"); break; fi
done
if [[ -z $browser ]]; then
  echo "SKIP: neither chromium-headless-shell nor chromium is installed (scripts/install-deps)"
  exit 77
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/softbench-report-browser-XXXXXX")
trap 'rm -rf "$work"' EXIT

# --no-sandbox: ctest may run as root (CI), where Chromium's sandbox refuses to start.
run_browser() {
  timeout 60 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$work/profile" \
    --virtual-time-budget=5000 "$@" 2> "$work/browser.log"
}
fail() { echo "FAIL: $*"; exit 1; }

"$sb" generate --scene round_ball --frames 30 --size 160x120 --quiet --out "$work/ds"
"$sb" track "$work/ds" --out "$work/ds/track.csv" > /dev/null
"$sb" eval "$work/ds" --track "$work/ds/track.csv" --no-chan-vese --json "$work/ds/eval.json" \
  --per-frame "$work/ds/eval-per-frame.csv" > /dev/null
"$sb" report "$work/ds" --out "$work/report.html"

# The page as the browser left it after load: the check wrote its verdict into the title and body.
run_browser --dump-dom "file://$work/report.html" > "$work/dom.html" || fail "browser exited $? ($(tail -1 "$work/browser.log"))"
title=$(grep -o '<title>[^<]*</title>' "$work/dom.html" || true)
echo "page title after load: $title"
grep -q 'data-script-error="' "$work/dom.html" && fail "script error: $title"
grep -q 'data-image-check="ok"' "$work/dom.html" || fail "images not all decoded: $title"
[[ $title == *"report ok (8 images)"* ]] || fail "expected 8 images (7 plots and the overlay), got $title"

run_browser --screenshot="$work/shot.png" --window-size=1100,4000 "file://$work/report.html" > /dev/null ||
  fail "screenshot: browser exited $?"
[[ -s $work/shot.png ]] || fail "no screenshot written"
cp "$work/shot.png" "$screenshot"
echo "screenshot: $screenshot"

# The check catches a broken image: the second image's data cut to garbage.
# (perl-base is part of every Debian system.)
perl -0pe '$n = 0; s{base64,[A-Za-z0-9+/]{200}}{++$n == 2 ? "base64,AAAA" : $&}ge' "$work/report.html" > "$work/broken.html"
run_browser --dump-dom "file://$work/broken.html" > "$work/broken-dom.html" || fail "browser exited $? on the damaged copy"
grep -q 'data-image-check="broken"' "$work/broken-dom.html" || fail "a damaged image was not caught"
# And a script error: a copy with a call to a function that does not exist.
perl -pe 's{</body>}{<script>noSuchFunction();</script></body>}' "$work/report.html" > "$work/script-error.html"
run_browser --dump-dom "file://$work/script-error.html" > "$work/script-error-dom.html" || fail "browser exited $? on the erring copy"
grep -q 'data-script-error="' "$work/script-error-dom.html" || fail "a script error was not caught"
echo "PASS"
