"""Table 6 in the paper's layout (rows: predictions, columns: sortings), our figure beside the
paper's in every column, the strongest simple baseline and the FWM upper bound; Markdown and
CSV; learning curves and the Category confusion matrix."""
import csv
import math

import numpy as np

from . import metrics
from .paper import PREDICTIONS, SORTINGS, SORTING_TITLES, PAPER, paper_best, better, HIGHER_IS_BETTER


def _fmt(key, v):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    return f"{v:.3f}" if key == "first_kick_speed" else f"{v:.2f}"


def _best(results, world, key):
    """(figure, sorting) of our best run of a world for a prediction, or (None, None)."""
    runs = [(r["figures"][key], s) for (w, s), r in results.items()
            if w == world and r.get("figures") and r["figures"].get(key) == r["figures"].get(key)]
    if not runs:
        return None, None
    return (max if HIGHER_IS_BETTER[key] else min)(runs)


def _baseline(results, key):
    """The strongest baseline over the WM runs: (figure, name) or (None, None)."""
    best = None
    for (w, s), r in results.items():
        if w != "noisy":
            continue
        name, v = metrics.best_baseline(key, r["baselines"].get(key, {}))
        if name is None:
            continue
        if key.startswith("index"):
            name = f"{name}, {SORTING_TITLES[s]}"
        if best is None or better(key, v, best[0]):
            best = (v, name)
    return best or (None, None)


def sortings_in(results):
    return [s for s in SORTINGS if any(k[1] == s for k in results)]


def write_csv(path, results):
    sortings = sortings_in(results)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        head = ["prediction", "type", "unit"]
        for s in sortings:
            head += [SORTING_TITLES[s], SORTING_TITLES[s] + " (paper)"]
        head += ["baseline", "baseline name", "paper best"]
        head += [f"FWM {SORTING_TITLES[s]}" for s in sortings]
        w.writerow(head)
        for key, title, kind, unit, _ in PREDICTIONS:
            row = [title, kind, unit]
            for s in sortings:
                r = results.get(("noisy", s))
                row += [_fmt(key, r["figures"][key]) if r else "", _fmt(key, PAPER[key][s])]
            bv, bn = _baseline(results, key)
            row += [_fmt(key, bv), bn or "", _fmt(key, paper_best(key)[0])]
            for s in sortings:
                r = results.get(("fullstate", s))
                row.append(_fmt(key, r["figures"][key]) if r else "")
            w.writerow(row)


def _table(results, world, with_paper):
    sortings = sortings_in(results)
    head = ["Prediction", "Type"]
    for s in sortings:
        head.append(SORTING_TITLES[s])
        if with_paper:
            head.append("paper")
    head += ["baseline"] if world == "noisy" else ["WM best", "gap"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for key, title, kind, unit, _ in PREDICTIONS:
        best, _ = _best(results, world, key)
        cells = [f"{title} ({unit})", kind]
        for s in sortings:
            r = results.get((world, s))
            v = r["figures"][key] if r else None
            txt = _fmt(key, v)
            cells.append(f"**{txt}**" if v is not None and v == best else txt)
            if with_paper:
                pv = PAPER[key][s]
                cells.append(f"*{_fmt(key, pv)}*" + (" ✓" if pv == paper_best(key)[0] else ""))
        if world == "noisy":
            bv, bn = _baseline(results, key)
            cells.append(f"{_fmt(key, bv)} ({bn})" if bn else "–")
        else:
            wm, _ = _best(results, "noisy", key)
            cells += [_fmt(key, wm), _fmt(key, best - wm) if best is not None and wm is not None else "–"]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def summary_rows(results):
    """Per prediction: paper best, ours WM best, beaten?, FWM best, baseline."""
    rows = []
    for key, title, kind, unit, _ in PREDICTIONS:
        pv, ps = paper_best(key)
        ov, os_ = _best(results, "noisy", key)
        fv, fs = _best(results, "fullstate", key)
        bv, bn = _baseline(results, key)
        rows.append({"key": key, "title": title, "unit": unit, "paper": pv, "paper_sorting": ps,
                     "ours": ov, "ours_sorting": os_, "beat": ov is not None and better(key, ov, pv),
                     "fwm": fv, "fwm_sorting": fs, "baseline": bv, "baseline_name": bn})
    return rows


def write_markdown(path, results, preface=""):
    lines = ["# Table 6: behaviour prediction, ours beside the paper's", ""]
    if preface:
        lines += [preface.rstrip(), ""]
    lines += ["## Summary: best sorting of each prediction", "",
              "| Prediction | paper best | ours, WM inputs | beats the paper | ours, FWM inputs (upper bound) | strongest baseline |",
              "|---|---|---|---|---|---|"]
    for r in summary_rows(results):
        k = r["key"]
        t = lambda v, s: f"{_fmt(k, v)} ({SORTING_TITLES[s]})" if s else "–"
        lines.append(f"| {r['title']} ({r['unit']}) | {t(r['paper'], r['paper_sorting'])} | "
                     f"{t(r['ours'], r['ours_sorting'])} | {'yes' if r['beat'] else 'no'} | "
                     f"{t(r['fwm'], r['fwm_sorting'])} | "
                     f"{_fmt(k, r['baseline']) + ' (' + r['baseline_name'] + ')' if r['baseline_name'] else '–'} |")
    lines += ["", "## WM inputs (what the holder saw), the paper's figure in italics beside ours", "",
              "Bold: our best sorting; ✓: the paper's best.", ""]
    lines += _table(results, "noisy", True)
    if any(w == "fullstate" for w, _ in results):
        lines += ["", "## FWM inputs (the same rows' fullstate features): the upper bound of noise", "",
                  "Gap: FWM best minus WM best (positive = FWM more accurate for %, a larger error for m/deg).", ""]
        lines += _table(results, "fullstate", False)
    lines += ["", "## Baselines (test rows of the WM runs; min-max over sortings)", "",
              "| Prediction | baseline | figure |", "|---|---|---|"]
    for key, title, kind, unit, _ in PREDICTIONS:
        named = {}
        for (w, s), r in results.items():
            if w == "noisy":
                for n, v in r["baselines"].get(key, {}).items():
                    if v == v:
                        named.setdefault(n, []).append(v)
        for n, vs in sorted(named.items()):
            fig = _fmt(key, min(vs)) if min(vs) == max(vs) else f"{_fmt(key, min(vs))} – {_fmt(key, max(vs))}"
            lines.append(f"| {title} | {n} | {fig} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def plot_learning_curves(path, results):
    plt = _plt()
    sortings = sortings_in(results)
    cols = 5
    rows = max(1, math.ceil(len(sortings) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.6 * rows), squeeze=False, sharey=True)
    for ax in axes.ravel():
        ax.set_visible(False)
    for ax, s in zip(axes.ravel(), sortings):
        ax.set_visible(True)
        for world, style in (("noisy", "-"), ("fullstate", "--")):
            r = results.get((world, s))
            if not r or not r["history"]:
                continue
            e = [h["epoch"] for h in r["history"]]
            tag = "WM" if world == "noisy" else "FWM"
            ax.plot(e, [h["train_loss"] for h in r["history"]], style, color="tab:blue", label=f"{tag} train")
            ax.plot(e, [h["val_loss"] for h in r["history"]], style, color="tab:orange", label=f"{tag} validation")
        ax.set_title(SORTING_TITLES[s])
        ax.set_xlabel("epoch")
    axes[0][0].set_ylabel("loss (sum over heads)")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_confusion(path, result):
    plt = _plt()
    c = np.asarray(result["category_confusion"], np.float64)
    names = result["category_names"]
    share = c / np.maximum(c.sum(1, keepdims=True), 1)
    fig, ax = plt.subplots(figsize=(4.6, 4))
    ax.imshow(share, cmap="Blues", vmin=0, vmax=1)
    for i in range(len(names)):
        for j in range(len(names)):
            ax.text(j, i, f"{100 * share[i, j]:.0f}%\n{int(c[i, j])}", ha="center", va="center", fontsize=7,
                    color="white" if share[i, j] > 0.6 else "black")
    ax.set_xticks(range(len(names)), names)
    ax.set_yticks(range(len(names)), names)
    ax.set_xlabel("predicted")
    ax.set_ylabel("true")
    ax.set_title(f"Category, {SORTING_TITLES[result['sorting']]} ({'WM' if result['world'] == 'noisy' else 'FWM'})")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
