"""Small synthetic datasets with learnable structure, for the unit tests (no collection)."""
import numpy as np

from .data import TrainingData, CATEGORY_NAMES, DESCRIPTION_NAMES, TEAM_SIZE


def make(rows=3000, matches=12, features=40, sorting="unum", world="noisy", seed=0, noise=0.0):
    rng = np.random.default_rng(seed)
    x = rng.normal(size=(rows, features)).astype(np.float32)
    x[:, -1] = 0.5                                   # a constant column (dropped in training)
    score = x[:, :TEAM_SIZE]                         # "openness" of the 11 teammates
    unum = score.argmax(1)                           # the most open teammate is the target
    category = np.select([x[:, 11] > 0.8, x[:, 11] < -0.8, x[:, 12] > 1.2], [0, 1, 3], 2)
    description = np.where(category == 2, (x[:, 13] > 0).astype(int) + 2 * (x[:, 14] > 0), 4 + np.minimum(category, 2))
    description = np.where(category == 3, 6, description)
    tx = 10 * x[:, 15] + 3 * x[:, 16]
    ty = -5 * x[:, 16]
    angle = np.degrees(np.arctan2(x[:, 17], x[:, 18]))
    speed = 1.5 + 0.5 * np.tanh(x[:, 19])
    if noise:
        x = x + noise * rng.normal(size=x.shape).astype(np.float32)
        x[:, -1] = 0.5
    labels = {"category": category, "target_unum": unum, "target_index": unum,
              "description": description, "target_x": tx, "target_y": ty,
              "first_kick_angle": angle, "first_kick_speed": speed}
    hold = category == 0
    masks = {"first_kick_angle": ~hold, "first_kick_speed": ~hold}
    hints = {"nearest_unum": np.abs(x[:, :TEAM_SIZE]).argmin(1), "open_unum": x[:, :TEAM_SIZE].argmax(1),
             "holder_body_deg": angle + rng.normal(0, 30, rows)}
    match = np.sort(rng.integers(0, matches, rows))
    names = [f"f{i}" for i in range(features)]
    return TrainingData(x, names, labels, masks, match, sorting, world, "0123456789abcdef",
                        CATEGORY_NAMES, DESCRIPTION_NAMES, hints, "synthetic")


class SyntheticSource:
    """A stand-in for DatasetSource: the same rows for every sorting; `fullstate` without noise."""

    def __init__(self, rows=3000, matches=12, features=40, seed=0, with_truth=True):
        self.rows, self.matches, self.features, self.seed, self.with_truth = rows, matches, features, seed, with_truth

    def load(self, sorting, world):
        if world == "fullstate" and not self.with_truth:
            return None
        return make(self.rows, self.matches, self.features, sorting, world, self.seed,
                    noise=0.0 if world == "fullstate" else 0.3)

    def fingerprint(self, world):
        if world == "fullstate" and not self.with_truth:
            return None
        return {"rows": self.rows, "matches": len(np.unique(make(self.rows, self.matches, self.features, seed=self.seed).match)),
                "features": self.features, "schema": "0123456789abcdef"}

    def describe(self):
        return f"synthetic, {self.rows} rows"
