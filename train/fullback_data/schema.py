"""schema.json: the dataset's layout as the C++ side wrote it."""
import json
import os

import numpy as np


class SchemaError(ValueError):
    """A schema.json that is missing, malformed, or not the one expected."""


class Schema:
    def __init__(self, doc, path="schema.json"):
        self.path = path
        try:
            if doc["format"] != "fullback-dataset":
                raise SchemaError(f"{path}: format is {doc['format']!r}, not 'fullback-dataset'")
            self.version = doc["version"]
            self.hash = doc["hash"]
            self.row_width = doc["row_width"]
            self.columns = doc["columns"]
            self.sections = {k: (v[0], v[1]) for k, v in doc["sections"].items()}
            self.slots = doc["slots"]
            self.sortings = list(doc["sortings"])
            self.label_values = doc["labels"]
            self.play_modes = list(doc["play_modes"])
            self.missing = doc["missing"]
        except KeyError as e:
            raise SchemaError(f"{path}: missing field {e}") from None
        if len(self.columns) != self.row_width:
            raise SchemaError(f"{path}: {len(self.columns)} columns but row_width {self.row_width}")
        self.names = [c["name"] for c in self.columns]
        self._index = {n: i for i, n in enumerate(self.names)}
        f0, fn = self.sections["features"]
        self.feature_begin, self.feature_count = f0, fn
        self.feature_names = self.names[f0:f0 + fn]
        feats = self.columns[f0:f0 + fn]
        self.shift = np.array([c["shift"] for c in feats], dtype=np.float64)
        self.scale = np.array([c["scale"] for c in feats], dtype=np.float64)

    def index(self, name):
        """Row column of `name`; KeyError naming it when there is none."""
        try:
            return self._index[name]
        except KeyError:
            raise KeyError(f"no column {name!r} in {self.path}") from None

    def feature_index(self, name):
        """Column of `name` within the features section."""
        i = self.index(name) - self.feature_begin
        if not 0 <= i < self.feature_count:
            raise KeyError(f"{name!r} is not a feature column")
        return i

    def team_block(self, team):
        """(first feature column, slot width) of 'ours' / 'theirs' within the features section."""
        s = self.slots["teammates" if team == "ours" else "opponents"]
        return s["begin"] - self.feature_begin, s["width"]

    def slot_feature(self, team, slot, feature):
        """Feature column of `feature` in slot `slot` (0-based) of a team."""
        prefix = "tm" if team == "ours" else "op"
        return self.feature_index(f"{prefix}{slot + 1}.{feature}")

    def normalise(self, features):
        """x' = (x - shift) * scale per the schema, then missing (NaN) -> 0. Returns float32."""
        x = np.asarray(features, dtype=np.float64)
        out = (x - self.shift) * self.scale
        out[np.isnan(out)] = 0.0
        return out.astype(np.float32)

    def label_names(self, label):
        """Value names of a coded label ('category', 'description'): index = stored code."""
        return list(self.label_values[label])

    def same_as(self, other):
        """'' when equal, else the first differing column or field."""
        if self.hash == other.hash and self.names == other.names:
            return ""
        for i, (a, b) in enumerate(zip(self.columns, other.columns)):
            if a != b:
                return f"column {i} {a.get('name')!r} differs"
        if self.row_width != other.row_width:
            return f"row_width {self.row_width} vs {other.row_width}"
        return "hash differs"


def load_schema(path):
    """Reads DIR/schema.json (or a schema.json path)."""
    if os.path.isdir(path):
        path = os.path.join(path, "schema.json")
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except FileNotFoundError:
        raise SchemaError(f"{path}: missing (not a fullback dataset directory?)") from None
    except json.JSONDecodeError as e:
        raise SchemaError(f"{path}:{e.lineno}:{e.colno}: {e.msg}") from None
    return Schema(doc, path)
