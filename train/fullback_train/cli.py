"""fullback_train DATA OUT [--quick]: every sorting and prediction of Table 6 on a collected
dataset, WM and FWM inputs, reports, plots, feature importance and exported weights."""
import argparse
import json
import os
import shutil
import sys
import time

import numpy as np

from . import importance, report, studies
from .model import TrainConfig
from .paper import SORTINGS, SORTING_TITLES, PREDICTION_KEYS
from .pipeline import run_table6, load_trained, run_name
from .split import split_by_match, split_rows_in_blocks

CLASSIFICATIONS = ("category", "unum", "unum_in_passes", "index", "index_in_passes", "description")


def parse(argv):
    p = argparse.ArgumentParser(prog="fullback_train", description=__doc__)
    p.add_argument("data", help="a dataset directory (schema.json beside its per-match files)")
    p.add_argument("out", help="output directory (results, plots, weights; reruns resume in it)")
    p.add_argument("--quick", action="store_true", help="tiny nets and few epochs (CI smoke run)")
    p.add_argument("--sortings", default=",".join(SORTINGS), help="comma-separated sorting names")
    p.add_argument("--worlds", default="noisy,fullstate", help="noisy (WM inputs), fullstate (FWM inputs)")
    p.add_argument("--hidden", default="", help="hidden layer widths, e.g. 128,64")
    p.add_argument("--max-epochs", type=int, default=0)
    p.add_argument("--max-seconds", type=float, default=-1, help="time budget per network (0: none)")
    p.add_argument("--budget-minutes", type=float, default=0,
                   help="time for the whole table: each net not started gets an equal share of what is left")
    p.add_argument("--max-train-rows", type=int, default=-1)
    p.add_argument("--batch", type=int, default=0)
    p.add_argument("--lr", type=float, default=0)
    p.add_argument("--threads", type=int, default=0, help="torch threads (0: torch's default)")
    p.add_argument("--max-matches", type=int, default=0, help="read only the first N match files (a fixed snapshot)")
    p.add_argument("--skip", default="", help="comma-separated steps to skip: importance,studies")
    p.add_argument("--report-only", action="store_true",
                   help="write the tables, plots and best net from the finished runs in OUT (no data read)")
    p.add_argument("--min-seconds", type=float, default=0,
                   help="with --report-only: leave out nets trained for less than this (a budget run out)")
    p.add_argument("--importance-rows", type=int, default=20000, help="training rows the random forest sees")
    p.add_argument("--permutation-rows", type=int, default=2000, help="test rows permutation importance scores")
    p.add_argument("--study-sizes", default="16;32;64,64;128,64;256,128", help="hidden sizes for the size study")
    return p.parse_args(argv)


def config_from(args):
    if args.quick:
        cfg = TrainConfig(hidden=(32,), max_epochs=4, patience=2, batch=256, max_seconds=20, val_rows=5000)
    else:
        cfg = TrainConfig()
    d = cfg.to_dict()
    if args.hidden:
        d["hidden"] = [int(x) for x in args.hidden.split(",")]
    if args.max_epochs:
        d["max_epochs"] = args.max_epochs
    if args.max_seconds >= 0:
        d["max_seconds"] = args.max_seconds
    if args.max_train_rows >= 0:
        d["max_train_rows"] = args.max_train_rows
    if args.batch:
        d["batch"] = args.batch
    if args.lr:
        d["lr"] = args.lr
    d["threads"] = args.threads
    d["hidden"] = tuple(d["hidden"])
    return TrainConfig(**d)


def best_sorting(results, world="noisy"):
    """The sorting whose net has the highest mean of the six classification accuracies."""
    scores = {s: np.mean([r["figures"][k] for k in CLASSIFICATIONS]) for (w, s), r in results.items() if w == world}
    return max(scores, key=scores.get) if scores else None


def model_card(result, source_desc):
    f, s = result["figures"], result["split"]
    lines = [f"# Behaviour predictor, sorting {result['sorting']} ({'WM' if result['world'] == 'noisy' else 'FWM'} inputs)", "",
             "Weights format v1 (docs/training.md), written by `scripts/train.sh`.", "",
             f"- data: {source_desc}; {result['data']['rows']} rows from {result['data']['matches']} matches, "
             f"split by match: {s['train_rows']} train / {s['val_rows']} validation / {s['test_rows']} test rows "
             f"({s['test_matches']} test matches)",
             f"- schema hash: {result['data']['schema']}, {result['data']['features']} inputs "
             f"({result['inputs_used']} vary in training; the rest have zero weights)",
             f"- sorting: {result['sorting']}, chosen as the best mean of the six classification accuracies",
             f"- network: {result['data']['features']}-{'-'.join(map(str, result['config']['hidden']))}-{result.get('outputs', '?')} "
             f"{result['config']['activation']} MLP, {result['parameters']} parameters, "
             f"{len(result['history'])} epochs ({result['stopped']}), {result['seconds']:.0f} s",
             "- heads: category, target_unum (1..11: the kick's target, the holder himself for a hold or "
             "dribble), target_index (0..10), pass_unum (1..11) and pass_index (0..10: the receiver, trained "
             "on pass rows), description (softmax each, the schema's class names as labels), target_pos (x, y in m, own-team frame), first_kick_angle (cos, sin; learnt on kicks other than holds), "
             "first_kick_speed (m/cycle)", "",
             "Test figures:", "", "| prediction | figure |", "|---|---|"]
    units = {"target_position": "m", "first_kick_angle": "deg", "first_kick_speed": "m/cycle"}
    for k in PREDICTION_KEYS:
        lines.append(f"| {k} | {f[k]:.3f} {units.get(k, '%')} |")
    return "\n".join(lines) + "\n"


def write_reports(args, cfg, results, describe, log):
    """table6.md/csv, plots, the best WM net and its card; returns the best sorting."""
    any_r = next(iter(results.values()))
    epochs = [len(r["history"]) for r in results.values()]
    seconds = [r["seconds"] for r in results.values()]
    stops = {}
    for r in results.values():
        stops[r["stopped"]] = stops.get(r["stopped"], 0) + 1
    preface = (f"Data: {describe}. Split by {any_r['split'].get('by', 'match')} (seed 2021): {any_r['split']['train_rows']} train / "
               f"{any_r['split']['val_rows']} validation / {any_r['split']['test_rows']} test rows "
               f"({any_r['split']['test_matches']} test matches). Network per sorting: "
               f"{any_r['data']['features']}-{'-'.join(map(str, cfg.hidden))}-{any_r.get('outputs', '?')} {cfg.activation} MLP "
               f"({any_r['parameters']} parameters), Adam (lr {cfg.lr:g}), batch {cfg.batch}, <= {cfg.max_epochs} epochs "
               f"with early stopping (patience {cfg.patience})"
               + (f", <= {cfg.max_train_rows} training rows" if cfg.max_train_rows else "")
               + (f", {args.budget_minutes:g} minutes for the whole table" if args.budget_minutes else "")
               + (f", <= {cfg.max_seconds:g} s per net" if cfg.max_seconds else "") + ". "
               + f"Epochs trained: {min(epochs)}-{max(epochs)} (stopped by " + ", ".join(
                   f"{k}: {v}" for k, v in sorted(stops.items())) + f"); {sum(seconds) / 60:.0f} min of training in all.")
    report.write_markdown(os.path.join(args.out, "table6.md"), results, preface)
    report.write_csv(os.path.join(args.out, "table6.csv"), results)
    report.plot_learning_curves(os.path.join(args.out, "learning_curves.png"), results)
    best = best_sorting(results)
    if best:
        report.plot_confusion(os.path.join(args.out, "category_confusion.png"), results[("noisy", best)])
        run_dir = os.path.join(args.out, "runs", run_name("noisy", best))
        shutil.copyfile(os.path.join(run_dir, "model.txt"), os.path.join(args.out, f"behaviour_{best}.txt"))
        with open(os.path.join(args.out, f"behaviour_{best}.md"), "w") as f:
            f.write(model_card(results[("noisy", best)], describe))
        log(f"fullback_train: best sorting {best}: {args.out}/behaviour_{best}.txt")

    return best


def report_only(args, cfg, sortings, worlds):
    """The reports from OUT/runs (runs made with this config), without reading the data."""
    from .pipeline import RESULT
    log = lambda text: print(text, file=sys.stderr, flush=True)
    results = {}
    for w in worlds:
        for s in sortings:
            path = os.path.join(args.out, "runs", run_name(w, s), RESULT)
            if not os.path.exists(path):
                log(f"fullback_train: no finished run {path}")
                continue
            with open(path) as f:
                r = json.load(f)
            stored = TrainConfig(**{**r["config"], "hidden": tuple(r["config"]["hidden"])})
            if stored.identity() != cfg.identity():
                log(f"fullback_train: {path} was made with other options: left out")
                continue
            if r["seconds"] < args.min_seconds:
                log(f"fullback_train: {path} trained only {r['seconds']:.0f} s: left out")
                continue
            results[(w, s)] = r
    if not results:
        sys.exit("fullback_train: no finished runs to report")
    r = next(iter(results.values()))
    describe = (f"{args.data}: {r['data']['rows']} rows with a decision from {r['data']['matches']} matches, "
                f"schema {r['data']['schema']}")
    write_reports(args, cfg, results, describe, log)
    return 0


def main(argv=None, source=None):
    """`source`: a stand-in for the dataset (tests); by default DATA read by DatasetSource."""
    args = parse(sys.argv[1:] if argv is None else argv)
    start = time.monotonic()
    cfg = config_from(args)
    sortings = [s for s in args.sortings.split(",") if s]
    for s in sortings:
        if s not in SORTINGS:
            sys.exit(f"fullback_train: unknown sorting '{s}' (one of {', '.join(SORTINGS)})")
    worlds = [w for w in args.worlds.split(",") if w]
    for w in worlds:
        if w not in ("noisy", "fullstate"):
            sys.exit(f"fullback_train: unknown world '{w}' (noisy or fullstate)")
    skip = set(x for x in args.skip.split(",") if x)
    os.makedirs(args.out, exist_ok=True)
    if args.report_only:
        return report_only(args, cfg, sortings, worlds)
    if source is None:
        from .source import DatasetSource
        try:
            source = DatasetSource(args.data, max_matches=args.max_matches)
        except (OSError, ValueError) as e:
            sys.exit(f"fullback_train: {e}")
    log = lambda text: print(text, file=sys.stderr, flush=True)
    log(f"fullback_train: {source.describe()}; nets {cfg.hidden}, batch {cfg.batch}, "
        f"<= {cfg.max_epochs} epochs, budget {cfg.max_seconds or 'none'} s per net")

    results = run_table6(source, args.out, sortings, worlds, cfg, log, budget_seconds=60.0 * args.budget_minutes)
    if not results:
        sys.exit("fullback_train: nothing trained")
    best = write_reports(args, cfg, results, source.describe(), log)

    if "importance" not in skip and ("noisy", "unum") in results:
        log("fullback_train: feature importance (random forest, permutation) on the Unum sorting")
        data = source.load("unum", "noisy")
        tr, va, te = (split_by_match(data.match) if len(np.unique(data.match)) >= 3
                      else split_rows_in_blocks(len(data)))
        trained = load_trained(os.path.join(args.out, "runs", run_name("noisy", "unum"), "trained.pt"))
        rf = importance.random_forest(data.subset(tr), rows=args.importance_rows if not args.quick else 2000,
                                      trees=40 if not args.quick else 10, depth=12)
        perm = importance.permutation(trained, data.subset(te), rows=args.permutation_rows if not args.quick else 500)
        cols = {"random forest (Category + Unum)": rf,
                "permutation, Category net (accuracy drop, pp)": perm["category"],
                "permutation, Unum net (accuracy drop, pp)": perm["target_unum"]}
        importance.write_csv(os.path.join(args.out, "importance.csv"), data.feature_names, cols)
        importance.plot(os.path.join(args.out, "importance.png"), data.feature_names, cols)

    if "studies" not in skip and not args.quick:
        sorting = "unum_fk" if "unum_fk" in sortings else sortings[0]
        data = source.load(sorting, "noisy")
        sizes = [tuple(int(x) for x in s.split(",")) for s in args.study_sizes.split(";") if s]
        size_rows = studies.size_study(data, os.path.join(args.out, "studies"), sizes, cfg, log)
        head_rows = studies.head_study(data, os.path.join(args.out, "studies"), cfg, log=log)
        studies.write_markdown(os.path.join(args.out, "size_and_heads.md"), size_rows, head_rows, sorting, len(data))
        studies.plot_sizes(os.path.join(args.out, "size.png"), size_rows)

    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump({"data": source.describe(), "best_sorting": best, "config": cfg.to_dict(),
                   "summary": report.summary_rows(results), "seconds": time.monotonic() - start}, f, indent=1)
    log(f"fullback_train: done in {time.monotonic() - start:.0f} s; {args.out}/table6.md")
    return 0
