#!/usr/bin/env bash
# floodline study / optimise from the command line (#15): the JSON contract, the same output for 1 and 2
# threads and (when Open MPI is installed) for 1 and 2 MPI ranks, --write reproduced by floodline index,
# bad input exit 2.
# Usage: study_test.sh FLOODLINE REPO_ROOT WORKDIR
set -euo pipefail
exe=$(realpath "$1"); root=$(realpath "$2"); work=$3
rm -rf "$work"; mkdir -p "$work"
data=$root/tests/data/study
fail=0
"$exe" study "$data/barge.yaml" "$data/study.yaml" --json --no-times --threads 1 --no-progress >"$work/t1.json"
"$exe" study "$data/barge.yaml" "$data/study.yaml" --json --no-times --threads 2 --no-progress >"$work/t2.json"
cmp -s "$work/t1.json" "$work/t2.json" && echo "same: 1 and 2 threads" || { echo "DIFFERENT: threads"; fail=1; }
/usr/bin/python3 - "$work/t1.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
assert len(d["points"]) == 6, len(d["points"])
for p in d["points"] + [d["base"]]:
    assert set(p["parameters"]) == {"bhd50", "wing"}, p["parameters"]
    for k in ("attained_index", "required_index", "passes", "partial_indices", "flooding_calculations"):
        assert k in p, k
    assert set(p["partial_indices"]) == {"ds", "dp", "dl"}
    assert "seconds" not in p  # --no-times
for p in d["points"]:
    assert abs(p["change"]["attained_index"] - (p["attained_index"] - d["base"]["attained_index"])) < 1e-15
print("json contract: ok")
PY
"$exe" study "$data/barge.yaml" "$data/study.yaml" --json --no-progress >"$work/timed.json"
/usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert all(p['seconds'] > 0 for p in d['points']); print('seconds: ok')" "$work/timed.json" || fail=1
"$exe" study "$data/barge.yaml" "$data/study.yaml" --csv --no-times --no-progress >"$work/t.csv"
[ "$(wc -l <"$work/t.csv")" -eq 8 ] && echo "csv: 8 lines" || { echo "CSV: wrong line count"; fail=1; }
"$exe" study "$data/barge.yaml" "$data/study.yaml" -o "$work/page" --no-progress >/dev/null
[ -s "$work/page/study.html" ] && [ -s "$work/page/study.json" ] && echo "page: written" || { echo "NO PAGE"; fail=1; }
if command -v mpirun >/dev/null 2>&1; then
  # Under AddressSanitizer (scripts/sanitize.sh) the ranks are checked for memory errors but not for leaks:
  # Open MPI's components, dlopened and closed again, leave allocations LeakSanitizer cannot even name.
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_plm_rsh_agent= \
    mpirun -np 2 --oversubscribe "$exe" study "$data/barge.yaml" "$data/study.yaml" --json --no-times \
    --threads 1 --no-progress >"$work/mpi.json"
  cmp -s "$work/t1.json" "$work/mpi.json" && echo "same: 1 and 2 MPI ranks" || { echo "DIFFERENT: MPI"; fail=1; }
  # Each rank checks its own points' geometry; a bad point in rank 1's half is still every rank's error.
  printf 'parameters:\n  - {name: bhd50, transverse_bulkhead: {x_m: 50}, range_m: [20, 80]}\nsweep: {list: [{bhd50: 50}, {bhd50: 52}, {bhd50: 54}, {bhd50: 76}]}\n' >"$work/late_bad.yaml"
  set +e
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_plm_rsh_agent= \
    mpirun -np 2 --oversubscribe "$exe" study "$data/barge.yaml" "$work/late_bad.yaml" --no-progress \
    >/dev/null 2>"$work/late_bad.err"; rc=$?
  set -e
  if [ $rc -eq 2 ] && [ "$(grep -c "'bhd50' = 76 m puts zone limit 4" "$work/late_bad.err")" -eq 2 ]; then
    echo "bad point on rank 1: exit 2, both ranks name it"
  else
    echo "MPI BAD INPUT: rc $rc"; cat "$work/late_bad.err"; fail=1
  fi
else
  echo "mpirun not installed: the MPI comparison is skipped"
fi
"$exe" optimise "$data/barge.yaml" "$data/study.yaml" --json --no-progress --write "$work/best.yaml" >"$work/opt.json"
"$exe" index "$work/best.yaml" --json --no-progress >"$work/best_index.json" 2>/dev/null
/usr/bin/python3 - "$work/opt.json" "$work/best_index.json" <<'PY' || fail=1
import json, sys
o = json.load(open(sys.argv[1])); i = json.load(open(sys.argv[2]))
b = o["best"]
assert o["algorithm"] == "COBYLA", o["algorithm"]
assert b["passes"]
assert b["attained_index"] == i["attained_index"], (b["attained_index"], i["attained_index"])
for k in ("ds", "dp", "dl"):
    assert b["partial_indices"][k] == i["partial"][k]["index"]
assert 6 <= b["parameters"]["wing"] <= 8
print("optimise --write reproduced by index: ok")
PY
set +e
printf 'parameters:\n  - {name: x, deck: {z_m: 3.3}, range_m: [3, 4]}\nsweep: {grid: {x: 2}}\n' >"$work/bad.yaml"
"$exe" study "$data/barge.yaml" "$work/bad.yaml" --no-progress >/dev/null 2>"$work/bad.err"; rc=$?
set -e
if [ $rc -eq 2 ] && grep -q "bad.yaml:2" "$work/bad.err"; then echo "bad input: exit 2 with its line"; else
  echo "BAD INPUT: rc $rc"; cat "$work/bad.err"; fail=1; fi
exit $fail
