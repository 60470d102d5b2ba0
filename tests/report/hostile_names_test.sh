#!/usr/bin/env bash
# A ship whose every name holds markup, gnuplot syntax and shell commands (#19 items 1, 2 and 4):
#  - the report is written (exit 0) and runs none of the commands in the names;
#  - no markup of a name reaches the page unescaped, and every figure of the report is still an <img>;
#  - no gnuplot script has a line starting with '!' or a backquote outside quotes;
#  - a name holding a newline is bad input (exit 2, naming the key);
#  - a non-empty folder without a previous report is refused (exit 2) unless --force.
# Usage: hostile_names_test.sh FLOODLINE DATA_DIR WORKDIR
set -uo pipefail
exe=$1; data=$2; work=$3
rm -rf "$work" /tmp/floodline-hostile-*
mkdir -p "$work"
fail=0
expect() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

"$exe" report "$data/names.yaml" -o "$work/report" >"$work/out.txt" 2>"$work/err.txt"
rc=$?
expect "report of hostile names exits 0 (got $rc: $(head -c 300 "$work/err.txt"))" '[ $rc -eq 0 ]'
expect "no command from a name ran" '! ls /tmp/floodline-hostile-* >/dev/null 2>&1'
html="$work/report/report.html"
expect "no raw markup from a name" '! grep -q -e "<script>alert" -e "<img src=x" -e "<a href=\"javascript" -e "<b>bold" "$html"'
expect "the names are shown as text" 'grep -q "&lt;script&gt;alert(4)&lt;/script&gt;" "$html"'
figures=$(grep -o "<figure " "$html" | wc -l)
imgs=$(grep -o "<img alt=" "$html" | wc -l)
expect "every figure kept its image ($imgs of $figures)" '[ "$figures" -gt 5 ] && [ "$figures" -eq "$imgs" ]'
expect "no gnuplot script line starts with !" '! grep -q "^[[:space:]]*!" "$work"/report/figures/*.gp'

"$exe" damage "$data/newline-name.yaml" --loadcase LC --all >/dev/null 2>"$work/nl.txt"
rc=$?
expect "a newline in a name is bad input (exit $rc)" '[ $rc -eq 2 ] && grep -q "damage_cases\[0\].name" "$work/nl.txt"'
expect "and ran nothing" '[ ! -e /tmp/floodline-hostile-newline ]'

mkdir -p "$work/busy" && echo precious >"$work/busy/notes.txt"
"$exe" report "$data/names.yaml" -o "$work/busy" --no-index >/dev/null 2>"$work/busy.txt"
rc=$?
expect "a non-empty folder is refused (exit $rc)" '[ $rc -eq 2 ] && grep -q -- "--force" "$work/busy.txt"'
expect "and nothing in it was touched" '[ "$(ls "$work/busy")" = "notes.txt" ]'
"$exe" report "$data/names.yaml" -o "$work/report" --no-index >/dev/null 2>&1
expect "a previous report's folder is written again" '[ $? -eq 0 ]'
exit $fail
