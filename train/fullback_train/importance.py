"""Feature importance (the paper's Fig. 4): a random forest on the Unum-sorted data, and the
permutation importance of the trained net's Category and Unum heads on test rows."""
import csv

import numpy as np
import torch

from . import heads as H


def random_forest(data, rows=30000, trees=60, depth=14, seed=2021):
    """Impurity importance of a forest predicting Category and Unum together (multi-output)."""
    from sklearn.ensemble import RandomForestClassifier
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(data), min(rows, len(data)), replace=False)
    t = H.head_targets(data, H.make_heads(data))
    y = np.stack([t["category"][0], t["target_unum"][0]], 1)[pick]
    x = np.nan_to_num(data.features[pick])
    forest = RandomForestClassifier(n_estimators=trees, max_depth=depth, max_features="sqrt",
                                    min_samples_leaf=5, n_jobs=1, random_state=seed)
    forest.fit(x, y)
    return forest.feature_importances_


def permutation(trained, data, rows=4000, repeats=1, seed=2021, head_names=("category", "target_unum")):
    """{head: accuracy drop (percentage points) per schema feature} when that feature's
    column is shuffled across rows; columns the net does not use score 0."""
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(data), min(rows, len(data)), replace=False)
    sub = data.subset(np.sort(pick))
    x = torch.from_numpy(trained.inputs.transform(sub.features).copy())
    t = H.head_targets(sub, trained.heads)
    by_name = {h.name: h for h in trained.heads}

    def accuracies(inp):
        with torch.no_grad():
            out = trained.net(inp).numpy()
        acc = {}
        for name in head_names:
            h = by_name[name]
            y, m = t[name]
            acc[name] = 100.0 * np.mean(out[m, h.offset:h.offset + h.size].argmax(1) == y[m]) if m.any() else 0.0
        return acc

    trained.net.eval()
    base = accuracies(x)
    used = np.flatnonzero(trained.inputs.used)
    drops = {name: np.zeros(len(trained.inputs.used)) for name in head_names}
    for col, feature in enumerate(used):
        keep = x[:, col].clone()
        total = {name: 0.0 for name in head_names}
        for _ in range(repeats):
            x[:, col] = keep[torch.from_numpy(rng.permutation(len(keep)))]
            acc = accuracies(x)
            for name in head_names:
                total[name] += base[name] - acc[name]
        x[:, col] = keep
        for name in head_names:
            drops[name][feature] = total[name] / repeats
    return drops


def write_csv(path, names, columns):
    """Full ranking: one row per feature, each method's score and rank (1 = most important)."""
    ranks = {k: np.argsort(np.argsort(-v)) + 1 for k, v in columns.items()}
    order = np.argsort(-next(iter(columns.values())))
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["feature"] + [x for k in columns for x in (k, k + " rank")])
        for i in order:
            w.writerow([names[i]] + [x for k in columns for x in (f"{columns[k][i]:.6g}", int(ranks[k][i]))])


def plot(path, names, columns, top=30):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(columns), figsize=(5.2 * len(columns), 0.24 * top + 1.5), squeeze=False)
    for ax, (title, v) in zip(axes[0], columns.items()):
        order = np.argsort(-v)[:top][::-1]
        ax.barh(range(len(order)), v[order], color="tab:blue")
        ax.set_yticks(range(len(order)), [names[i] for i in order], fontsize=7)
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
