#!/usr/bin/env python3
"""Table 5 of the study beside the engine's, cell by cell, as Markdown (for docs/reproduction.md).

    python3 tables.py [path/to/floodline]      # default: ../../build/src/floodline

Runs `floodline gm-table ship.yaml --gm added_weight --json` (the GM the fit used) and prints: the residual
of every cell, the summary figures the regression test asserts, and the cells that move against the study's
direction.
"""
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
args = [a for a in sys.argv[1:] if not a.startswith("--")]
exe = args[0] if args else os.path.join(HERE, "..", "..", "build", "src", "floodline")
if "--loadcases" in sys.argv:
    with open(os.path.join(HERE, "..", "..", "tests", "data", "reference-study", "table4_load_cases.csv")) as f:
        t4 = list(csv.DictReader(f))
    print("| load case | Δ (t) | Table 4 draft (m) | draft AP / amidships / FP (m) | trim (m) | KG (m) | LCG (m) | "
          "FSM (t·m) | GM fluid (m) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in t4:
        j = json.loads(subprocess.run([exe, "loadcase", os.path.join(HERE, "ship.yaml"), "--loadcase", r["load_case"],
                                       "--json"], check=True, capture_output=True, text=True).stdout)
        l, e = j["loadcase"], j["equilibrium"]
        print(f"| {r['load_case']} | {l['displacement_t']:.0f} | {float(r['draft_m']):.3f} | {e['draft_aft_m']:.3f} / "
              f"{e['draft_m']:.3f} / {e['draft_fwd_m']:.3f} | {e['trim_m']:.3f} | {l['vcg_m']:.3f} | {l['lcg_m']:.2f} | "
              f"{l['free_surface_moment_tm']:.0f} | {e['gm_m']:.3f} |")
    sys.exit(0)
out = subprocess.run([exe, "gm-table", os.path.join(HERE, "ship.yaml"), "--gm", "added_weight", "--json"],
                     check=True, capture_output=True, text=True).stdout
engine = json.loads(out)
with open(os.path.join(HERE, "..", "..", "tests", "data", "reference-study", "table5_gm_damage.csv")) as f:
    study = list(csv.DictReader(f))
lcs = [f"LC{k}" for k in range(1, 9)]
col = {name: i for i, name in enumerate(engine["loadcases"])}
intact_study = {lc: float(study[0][lc]) for lc in lcs}
intact_study["LC6"] = 7.051  # docs/reproduction.md: the unaffected value of LC6
intact_engine = {lc: engine["intact_gm_m"][col[lc]] for lc in lcs}
rows = {r["case"]: r for r in engine["rows"]}

print("| case | tank | " + " | ".join(lcs) + " |")
print("|---|---|" + "---|" * len(lcs))
print("| intact | | " + " | ".join(f"{intact_study[lc]:.3f} / {intact_engine[lc]:.3f}" for lc in lcs) + " |")
res, against, unchanged = [], [], 0
for r in study[1:]:
    e = rows[r["case"]]
    cells = []
    for lc in lcs:
        want, got = float(r[lc]), e["gm_m"][col[lc]]
        d = got - want
        res.append(abs(d))
        ds, de = want - intact_study[lc], got - intact_engine[lc]
        mark = ""
        if abs(ds) < 5e-4:
            unchanged += 1
            mark = " =" if abs(de) < 1e-9 else " ≠"
        elif ds * de <= 0:
            against.append((r["case"], lc, ds, de))
            mark = " ↯"
        cells.append(f"{want:.3f} / {got:.3f} ({d:+.3f}){mark}")
    print(f"| {r['case']} | {r['compartment']} | " + " | ".join(cells) + " |")
print()
print(f"cells {len(res)}, mean |residual| {sum(res) / len(res):.4f} m, max {max(res):.4f} m, "
      f"unchanged cells {unchanged}")
print("against the study's direction (case, load case, study shift, engine shift):")
for a in against:
    print(f"  {a[0]} {a[1]}: {a[2]:+.4f} vs {a[3]:+.4f}")
