#!/usr/bin/python3
"""Plots an experiment's goal distributions (the Cyrus 2021 TDP's Fig. 1) from its report.json:
per arm the share of matches with 0, 1, 2, ... goals scored, conceded, and the goal difference.

usage: plot_experiment.py report.json goals.png   (needs Debian's python3-matplotlib)
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def grouped(ax, arms, key, title, xlabel):
    keys = sorted({int(k) for a in arms for k in a[key]})
    if not keys:
        ax.set_title(title + " (no matches)")
        return
    xs = list(range(min(keys), max(keys) + 1))
    width = 0.8 / max(1, len(arms))
    for i, a in enumerate(arms):
        n = max(1, a["valid"])
        shares = [100.0 * a[key].get(str(x), 0) / n for x in xs]
        offset = (i - (len(arms) - 1) / 2) * width
        ax.bar([x + offset for x in xs], shares, width=width, label=f"{a['label']} (n={a['valid']})")
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("% of matches")
    ax.set_xticks(xs)
    ax.legend(fontsize=8)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        r = json.load(f)
    arms = r["arms"]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    grouped(axes[0], arms, "goals_for_distribution", "goals scored", "goals")
    grouped(axes[1], arms, "goals_against_distribution", f"goals conceded (opponent {r['opponent']})", "goals")
    grouped(axes[2], arms, "goal_difference_distribution", "goal difference", "goals for - goals against")
    fig.suptitle(f"{r['experiment']}: goal distributions per arm, {r['half_time_seconds']} s halves")
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=100)


if __name__ == "__main__":
    main()
