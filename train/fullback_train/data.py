"""The training view of a dataset: one sorting, one world (noisy WM or fullstate truth),
features already normalised by the schema, labels, masks and the match of every row.

Everything here comes from the dataset's own reader (fullback_data) and its schema.json; this
module never lists columns. `hints` holds what the simple baselines need (the nearest and the
most open teammate, the holder's body direction); a dataset without them reports no such
baseline rather than a made-up one."""
from dataclasses import dataclass, field

import numpy as np

CATEGORY_NAMES = ("hold", "dribble", "pass", "shoot")
DESCRIPTION_NAMES = ("direct", "lead", "through", "cross", "dribble", "hold", "shoot")
TEAM_SIZE = 11

CLASS_LABELS = ("category", "target_unum", "target_index", "description")
REGRESSION_LABELS = ("target_x", "target_y", "first_kick_angle", "first_kick_speed")


@dataclass
class TrainingData:
    features: np.ndarray                 # (N, F) float32, schema-normalised, in `sorting` order
    feature_names: list
    labels: dict                         # name -> (N,) array; classes as 0-based int64
    masks: dict                          # name -> (N,) bool: rows where the label means something
    match: np.ndarray                    # (N,) int64: the match each row comes from
    sorting: str
    world: str                           # "noisy" (WM) or "fullstate" (FWM truth columns)
    schema_hash: str = "none"
    category_names: tuple = CATEGORY_NAMES
    description_names: tuple = DESCRIPTION_NAMES
    hints: dict = field(default_factory=dict)   # name -> (N,) array, see module doc
    source: str = ""

    def __post_init__(self):
        n = len(self.features)
        if self.features.ndim != 2:
            raise ValueError(f"features must be 2-D, got shape {self.features.shape}")
        if len(self.feature_names) != self.features.shape[1]:
            raise ValueError(f"{len(self.feature_names)} feature names for {self.features.shape[1]} columns")
        for group in (self.labels, self.masks, self.hints):
            for name, a in group.items():
                if len(a) != n:
                    raise ValueError(f"'{name}' has {len(a)} rows, features have {n}")
        if len(self.match) != n:
            raise ValueError(f"match has {len(self.match)} rows, features have {n}")
        for name in CLASS_LABELS + REGRESSION_LABELS:
            if name not in self.labels:
                raise ValueError(f"label '{name}' missing")
            self.masks.setdefault(name, np.ones(n, dtype=bool))

    def __len__(self):
        return len(self.features)

    @property
    def is_pass(self):
        return self.labels["category"] == self.category_names.index("pass")

    @property
    def is_hold(self):
        if "hold" not in self.category_names:
            return np.zeros(len(self), bool)
        return self.labels["category"] == self.category_names.index("hold")

    def subset(self, rows):
        """The same data restricted to `rows` (an index array or a boolean mask)."""
        pick = lambda d: {k: v[rows] for k, v in d.items()}
        return TrainingData(self.features[rows], self.feature_names, pick(self.labels),
                            pick(self.masks), self.match[rows], self.sorting, self.world,
                            self.schema_hash, self.category_names, self.description_names,
                            pick(self.hints), self.source)
