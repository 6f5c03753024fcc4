#!/usr/bin/python3
"""Plots the goal distributions of a fullback-match summary.json as a PNG.

usage: plot_goals.py summary.json goals.png   (needs Debian's python3-matplotlib)
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def bars(ax, dist, title, color):
    keys = sorted(int(k) for k in dist)
    ax.bar(keys, [dist[str(k)] for k in keys], color=color)
    ax.set_title(title)
    ax.set_xlabel("goals")
    ax.set_ylabel("matches")
    if keys:
        ax.set_xticks(range(min(keys), max(keys) + 1))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        s = json.load(f)
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    bars(axes[0], s["goals_for_distribution"], f"goals for ({s['left']})", "tab:blue")
    bars(axes[1], s["goals_against_distribution"], f"goals against ({s['right']})", "tab:red")
    bars(axes[2], s["goal_difference_distribution"], "goal difference", "tab:gray")
    axes[2].set_xlabel("goals for - goals against")
    w = s["win_rate"]
    e = s["expected_win_rate"]
    fig.suptitle(
        f"{s['left']} vs {s['right']}: W {s['wins']} D {s['draws']} L {s['losses']}, "
        f"win rate {100 * w['value']:.1f}% [{100 * w['ci95'][0]:.1f}, {100 * w['ci95'][1]:.1f}], "
        f"expected {100 * e['value']:.1f}%"
    )
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=100)


if __name__ == "__main__":
    main()
