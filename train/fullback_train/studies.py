"""Two one-off studies that justify the Table 6 set-up: accuracy against network size (the
budget), and one multi-head net against single-head nets (one net per sorting is enough)."""
import os

import numpy as np

from . import heads as H
from .model import TrainConfig
from .pipeline import train_one, finished, fingerprint


def size_study(data, out_dir, sizes, config, log=print):
    """[(hidden, parameters, seconds, figures)] for each hidden-layer tuple, same data/split."""
    rows = []
    for hidden in sizes:
        cfg = TrainConfig(**{**config.to_dict(), "hidden": tuple(hidden)})
        run_dir = os.path.join(out_dir, "size-" + "x".join(map(str, hidden)))
        r = finished(run_dir, cfg, fingerprint(data)) or train_one(data, run_dir, cfg)
        log(f"size {hidden}: {r['parameters']} parameters, {r['seconds']:.0f} s, "
            f"category {r['figures']['category']:.2f} %, unum {r['figures']['unum']:.2f} %")
        rows.append({"hidden": list(hidden), "parameters": r["parameters"], "seconds": r["seconds"],
                     "epochs": len(r["history"]), "figures": r["figures"]})
    return rows


def head_study(data, out_dir, config, names=("category", "target_unum", "description"), log=print):
    """{head: (multi-head accuracy, single-head accuracy)} on the same split."""
    multi_dir = os.path.join(out_dir, "heads-multi")
    multi = finished(multi_dir, config, fingerprint(data)) or train_one(data, multi_dir, config)
    out = {}
    for name in names:
        run_dir = os.path.join(out_dir, f"heads-single-{name}")
        heads = H.only(H.make_heads(data), {name})
        r = finished(run_dir, config, fingerprint(data)) or train_one(data, run_dir, config, heads=heads)
        out[name] = (multi["head_accuracy"][name], r["head_accuracy"][name])
        log(f"head {name}: multi-head {out[name][0]:.2f} %, single-head {out[name][1]:.2f} %")
    return out


def write_markdown(path, sizes=None, heads=None, sorting="", rows=0):
    lines = ["# Network size and heads", ""]
    if sizes:
        lines += [f"Accuracy against size, sorting {sorting}, {rows} rows (same split, same budget).", "",
                  "| hidden layers | parameters | epochs | seconds | Category % | Unum % | Unum in passes % | TargetPosition m |",
                  "|---|---|---|---|---|---|---|---|"]
        for r in sizes:
            f = r["figures"]
            lines.append(f"| {'-'.join(map(str, r['hidden']))} | {r['parameters']} | {r['epochs']} | {r['seconds']:.0f} | "
                         f"{f['category']:.2f} | {f['unum']:.2f} | {f['unum_in_passes']:.2f} | {f['target_position']:.2f} |")
        lines.append("")
    if heads:
        lines += [f"One multi-head net against one net per prediction (sorting {sorting}):", "",
                  "| prediction | multi-head % | single-head % |", "|---|---|---|"]
        for name, (m, s) in heads.items():
            lines.append(f"| {name} | {m:.2f} | {s:.2f} |")
        lines.append("")
    with open(path, "w") as f:
        f.write("\n".join(lines))


def plot_sizes(path, sizes):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.4))
    p = [r["parameters"] for r in sizes]
    for key, label in (("category", "Category"), ("unum", "Unum"), ("unum_in_passes", "Unum in passes")):
        ax.plot(p, [r["figures"][key] for r in sizes], "o-", label=label)
    ax.set_xscale("log")
    ax.set_xlabel("parameters")
    ax.set_ylabel("test accuracy %")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
