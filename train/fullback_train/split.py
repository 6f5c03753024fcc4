"""Split rows by match: every row of a match lands on one side only, so a net is never tested
on the same match (the same players, the same situations a cycle apart) it learned from."""
import numpy as np


def split_by_match(match, fractions=(0.8, 0.1, 0.1), seed=2021):
    """Index arrays (train, validation, test) over rows, whole matches per side, with a fixed
    seed. Matches are shuffled, then handed out until each side holds its share of the rows."""
    match = np.asarray(match)
    if len(fractions) != 3 or any(f < 0 for f in fractions) or abs(sum(fractions) - 1) > 1e-9:
        raise ValueError(f"fractions must be three shares summing to 1, got {fractions}")
    ids, counts = np.unique(match, return_counts=True)
    if len(ids) < 3:
        raise ValueError(f"splitting by match needs at least 3 matches, the data has {len(ids)}")
    order = np.random.default_rng(seed).permutation(len(ids))
    ids, counts = ids[order], counts[order]
    total = counts.sum()

    def take(cum, share):
        # How many leading matches bring the rows closest to `share` (at least one).
        k = int(np.argmin(np.abs(cum - share))) + 1
        return max(1, k)

    n_test = take(np.cumsum(counts), fractions[2] * total)
    n_test = min(n_test, len(ids) - 2)
    n_val = take(np.cumsum(counts[n_test:]), fractions[1] * total)
    n_val = min(n_val, len(ids) - n_test - 1)
    side = np.zeros(len(ids), dtype=np.int64)
    side[:n_test] = 2
    side[n_test:n_test + n_val] = 1
    sorted_ids, inverse = np.unique(match, return_inverse=True)
    row_side = side[np.argsort(ids)][inverse]
    return tuple(np.flatnonzero(row_side == s) for s in range(3))
