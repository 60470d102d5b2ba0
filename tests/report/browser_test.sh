#!/usr/bin/env bash
# The report in a real browser: headless Chromium opens report.html from the file system, with the network
# off. Passes when the page logs nothing to the console, every figure decodes to a non-empty image (the page's
# own check, read back from the DOM), the expected sections and verdicts are there, and a screenshot is taken.
# Usage: browser_test.sh FLOODLINE SHIP OUTDIR MIN_FIGURES [TEXT ...]   (each TEXT must appear in the page)
set -euo pipefail
floodline=$1 ship=$2 out=$3 min_figures=$4
shift 4
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "FAIL: chromium not found (Debian package chromium; scripts/install-deps.sh installs it)"; exit 1
fi
rm -rf "$out"
"$floodline" report "$ship" -o "$out" --json > "$out.json"
html="$out/report.html"
[ -s "$html" ] || { echo "FAIL: no $html"; exit 1; }
flags=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --disable-background-networking
       --disable-component-update --disable-sync --no-first-run --no-default-browser-check
       --user-data-dir="$out/.chromium" --enable-logging=stderr --v=0 --virtual-time-budget=10000)
"$browser" "${flags[@]}" --dump-dom "file://$html" > "$out/dom.html" 2> "$out/console.log" || {
  echo "FAIL: chromium exited with an error"; tail -20 "$out/console.log"; exit 1; }
if grep -E "CONSOLE|Uncaught" "$out/console.log"; then echo "FAIL: the page wrote to the console"; exit 1; fi
total=$(grep -o 'data-figures="[0-9]*"' "$out/dom.html" | grep -o '[0-9]*' || true)
ok=$(grep -o 'data-figures-ok="[0-9]*"' "$out/dom.html" | grep -o '[0-9]*' || true)
[ -n "$total" ] || { echo "FAIL: the page's figure check did not run"; exit 1; }
echo "figures: $ok of $total displayed"
[ "$total" = "$ok" ] || { echo "FAIL: $((total - ok)) figure(s) did not display"; exit 1; }
[ "$total" -ge "$min_figures" ] || { echo "FAIL: $total figures, expected at least $min_figures"; exit 1; }
for text in "$@"; do
  grep -q -- "$text" "$out/dom.html" || { echo "FAIL: the page does not say '$text'"; exit 1; }
done
"$browser" "${flags[@]}" --hide-scrollbars --window-size=1280,4000 --screenshot="$out/screenshot.png" \
  "file://$html" 2>> "$out/console.log" >/dev/null
size=$(stat -c %s "$out/screenshot.png" 2>/dev/null || echo 0)
[ "$size" -gt 20000 ] || { echo "FAIL: screenshot missing or blank ($size bytes)"; exit 1; }
echo "PASS: $html, screenshot $out/screenshot.png ($size bytes)"
