"""Checks what scripts/train.sh wrote into OUT (the CI smoke run): every sorting x world has
its result and weights, the tables hold the nine predictions in the paper's layout, the plots
and the importance ranking exist.  python3 -m fullback_train.check OUT [--worlds noisy,fullstate]"""
import argparse
import csv
import json
import os
import sys

from .export import WeightsFile
from .paper import SORTINGS, SORTING_TITLES, PREDICTIONS
from .pipeline import run_name


def problems(out, worlds):
    bad = []
    need = ["table6.md", "table6.csv", "learning_curves.png", "category_confusion.png", "importance.png",
            "importance.csv", "summary.json"]
    bad += [f"{out}/{n} missing" for n in need if not os.path.exists(os.path.join(out, n))]
    for w in worlds:
        for s in SORTINGS:
            d = os.path.join(out, "runs", run_name(w, s))
            try:
                wf = WeightsFile(os.path.join(d, "model.txt"))
                if (wf.sorting, wf.world) != (s, w):
                    bad.append(f"{d}/model.txt: sorting {wf.sorting} world {wf.world}")
                with open(os.path.join(d, "result.json")) as f:
                    r = json.load(f)
                if sorted(r["figures"]) != sorted(p[0] for p in PREDICTIONS):
                    bad.append(f"{d}/result.json: figures {sorted(r['figures'])}")
            except (OSError, ValueError, KeyError) as e:
                bad.append(f"{d}: {e}")
    if os.path.exists(os.path.join(out, "table6.csv")):
        with open(os.path.join(out, "table6.csv"), newline="") as f:
            rows = list(csv.reader(f))
        if [r[0] for r in rows[1:]] != [p[1] for p in PREDICTIONS]:
            bad.append(f"table6.csv rows: {[r[0] for r in rows[1:]]}")
        for s in SORTINGS:
            if SORTING_TITLES[s] not in rows[0] or SORTING_TITLES[s] + " (paper)" not in rows[0]:
                bad.append(f"table6.csv: no {SORTING_TITLES[s]} column with the paper's beside it")
    if os.path.exists(os.path.join(out, "importance.csv")):
        with open(os.path.join(out, "importance.csv")) as f:
            n = sum(1 for _ in f) - 1
        if n < 30:
            bad.append(f"importance.csv ranks {n} features")
    return bad


def main(argv=None):
    p = argparse.ArgumentParser(prog="fullback_train.check")
    p.add_argument("out")
    p.add_argument("--worlds", default="noisy,fullstate")
    a = p.parse_args(argv)
    bad = problems(a.out, [w for w in a.worlds.split(",") if w])
    for b in bad:
        print("check:", b, file=sys.stderr)
    print(f"check: {a.out}: {'ok' if not bad else str(len(bad)) + ' problems'}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
