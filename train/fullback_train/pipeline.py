"""Every sorting x world: split by match, train, score, export; one directory per network,
each resumable (checkpoint.pt during training, result.json when done)."""
import json
import os
import time
from dataclasses import asdict, replace

import numpy as np
import torch

from . import export, heads as H, metrics
from .model import TrainConfig, Trained, InputScaler, make_mlp, fit
from .progress import Progress
from .split import split_by_match, split_rows_in_blocks

RESULT = "result.json"


def run_name(world, sorting):
    return f"{'wm' if world == 'noisy' else 'fwm'}-{sorting}"


def save_trained(path, trained):
    torch.save({"net": trained.net.state_dict(), "heads": [asdict(h) for h in trained.heads],
                "inputs": trained.inputs.to_dict(), "targets": trained.targets.to_dict(),
                "config": trained.config.to_dict(), "history": trained.history,
                "seconds": trained.seconds, "stopped": trained.stopped}, path)


def load_trained(path):
    d = torch.load(path)
    heads = [H.Head(**{**h, "labels": tuple(h["labels"])}) for h in d["heads"]]
    config = TrainConfig(**{**d["config"], "hidden": tuple(d["config"]["hidden"])})
    inputs = InputScaler.from_dict(d["inputs"])
    net = make_mlp(int(inputs.used.sum()), config.hidden, H.width(heads), config.activation)
    net.load_state_dict(d["net"])
    net.eval()
    return Trained(net, heads, inputs, H.TargetScaler.from_dict(d["targets"]), config,
                   d["history"], d["seconds"], d["stopped"])


def fingerprint(data):
    """What a finished run must have been trained on to be reused: rows, matches, columns."""
    return {"rows": int(len(data)), "matches": int(len(np.unique(data.match))),
            "features": int(data.features.shape[1]), "schema": data.schema_hash}


def confusion(pred, y, m, n):
    c = np.zeros((n, n), np.int64)
    np.add.at(c, (y[m], pred[m]), 1)
    return c


def train_one(data, run_dir, config, progress=None, heads=None, seed=2021):
    """Trains, scores and exports one network; returns its result (also in run_dir/result.json)."""
    os.makedirs(run_dir, exist_ok=True)
    heads = heads or H.make_heads(data)
    split_by = "match"
    if len(np.unique(data.match)) >= 3:
        tr, va, te = split_by_match(data.match, seed=seed)
    else:
        split_by = "row blocks (fewer than 3 matches)"
        tr, va, te = split_rows_in_blocks(len(data), seed=seed)
    train, val, test = data.subset(tr), data.subset(va), data.subset(te)
    cb = progress.epoch if progress else None
    trained = fit(train, val, heads, config, checkpoint=os.path.join(run_dir, "checkpoint.pt"), progress=cb)
    pred = trained.predict(test.features)
    targets = H.head_targets(test, heads)
    result = {
        "world": data.world, "sorting": data.sorting, "data": fingerprint(data),
        "split": {"by": split_by, "train_rows": len(tr), "val_rows": len(va), "test_rows": len(te),
                  "train_matches": int(len(np.unique(train.match))),
                  "test_matches": int(len(np.unique(test.match)))},
        "config": config.to_dict(), "heads": [h.name for h in heads], "outputs": H.width(heads),
        "figures": metrics.figures(pred, targets, test) if H.is_table6(heads) else {},
        "baselines": metrics.baselines(train, test),
        "history": trained.history, "seconds": trained.seconds, "stopped": trained.stopped,
        "parameters": int(sum(p.numel() for p in trained.net.parameters())),
        "inputs_used": int(trained.inputs.used.sum()),
    }
    if any(h.name == "category" for h in heads):
        y, m = targets["category"]
        result["category_confusion"] = confusion(pred["category"], y, m, len(data.category_names)).tolist()
        result["category_names"] = list(data.category_names)
    if H.is_table6(heads):
        export.write(os.path.join(run_dir, "model.txt"), trained, data.schema_hash, data.sorting, data.world,
                     comment=f"Fullback behaviour predictor, {data.world} inputs, sorting {data.sorting}\n"
                             f"trained on {len(tr)} rows of {data.source or 'a dataset'}")
    result["head_accuracy"] = {
        h.name: float(100 * np.mean(pred[h.name][targets[h.name][1]] == targets[h.name][0][targets[h.name][1]]))
        for h in heads if h.kind == "class" and targets[h.name][1].any()}
    save_trained(os.path.join(run_dir, "trained.pt"), trained)
    with open(os.path.join(run_dir, RESULT), "w") as f:
        json.dump(result, f, indent=1)
    ckpt = os.path.join(run_dir, "checkpoint.pt")
    if os.path.exists(ckpt):
        os.remove(ckpt)
    return result


def finished(run_dir, config, fp):
    """The stored result of a run, when it was made with this config on this data."""
    path = os.path.join(run_dir, RESULT)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        r = json.load(f)
    if not r.get("config") or r.get("data") != fp:
        return None
    stored = TrainConfig(**{**r["config"], "hidden": tuple(r["config"]["hidden"])})
    return r if stored.identity() == config.identity() else None


def run_table6(source, out_dir, sortings, worlds, config, log=None, budget_seconds=0.0, clock=time.monotonic):
    """{(world, sorting): result} for every pair (skipping those already done).
    `budget_seconds` (0: none): the whole plan's time; each net not started gets an equal
    share of what is left (and at most config.max_seconds when that is set)."""
    plan = [(w, s) for w in worlds for s in sortings]
    progress = Progress(len(plan), config.max_epochs, config.max_seconds, write=log)
    results = {}
    start, base = clock(), config
    for i, (world, sorting) in enumerate(plan):
        if budget_seconds:
            share = max(1.0, (budget_seconds - (clock() - start)) / (len(plan) - i))
            limit = min(share, base.max_seconds) if base.max_seconds else share
            config = replace(base, max_seconds=limit)
            progress.max_seconds = limit
        name = run_name(world, sorting)
        progress.begin(i, name)
        run_dir = os.path.join(out_dir, "runs", name)
        # A source that can say what a load would hold lets a finished run be reused unread.
        quick_fp = source.fingerprint(world) if hasattr(source, "fingerprint") else None
        done = finished(run_dir, config, quick_fp) if quick_fp else None
        data = None
        if not done:
            data = source.load(sorting, world)
            if data is None:
                progress.line(f"[{i + 1}/{len(plan)} {name}] no {world} columns in the dataset: skipped")
                progress.finish(0.0)
                continue
            done = finished(run_dir, config, fingerprint(data))
        if done:
            progress.line(f"[{i + 1}/{len(plan)} {name}] done before: reused {run_dir}/{RESULT}")
            progress.finish(done["seconds"])
        else:
            progress.line(f"[{i + 1}/{len(plan)} {name}] {len(data)} rows, {data.features.shape[1]} features, "
                          f"{len(np.unique(data.match))} matches")
            done = train_one(data, run_dir, config, progress)
            progress.finish()
            f = done["figures"]
            progress.line(f"[{i + 1}/{len(plan)} {name}] test: " +
                          " ".join(f"{k}={v:.3g}" for k, v in f.items()))
        results[(world, sorting)] = done
    return results
