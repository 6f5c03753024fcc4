"""The multi-head output of one network: the slices of its last layer, what each slice
predicts, how it is trained (cross-entropy or squared error on standardised targets) and how
it is exported (the `output` lines of weights format v1)."""
from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F

from .data import TEAM_SIZE


@dataclass(frozen=True)
class Head:
    name: str            # the head name a plugin asks for (contracts: weights format v1)
    kind: str            # "class" or "regression"
    size: int
    labels: tuple        # one label per output (class names, or "x y" / "cos sin")
    offset: int = 0


TABLE6_HEADS = ("category", "target_unum", "target_index", "pass_unum", "pass_index", "description",
                "target_pos", "first_kick_angle", "first_kick_speed")


def make_heads(data):
    """The nine heads of the Table 6 network for a dataset (class counts from the data).
    `pass_unum` / `pass_index` are the receiver given that the holder passes: trained on pass rows
    only (the paper's "in passes" predictions), so they never answer "the holder himself", which
    `target_unum` must for the 70 % of rows that hold or dribble."""
    raw = [
        ("category", "class", tuple(data.category_names)),
        ("target_unum", "class", tuple(str(u) for u in range(1, TEAM_SIZE + 1))),
        ("target_index", "class", tuple(str(i) for i in range(TEAM_SIZE))),
        ("pass_unum", "class", tuple(str(u) for u in range(1, TEAM_SIZE + 1))),
        ("pass_index", "class", tuple(str(i) for i in range(TEAM_SIZE))),
        ("description", "class", tuple(data.description_names)),
        ("target_pos", "regression", ("x", "y")),
        ("first_kick_angle", "regression", ("cos", "sin")),
        ("first_kick_speed", "regression", ("speed",)),
    ]
    heads, offset = [], 0
    for name, kind, labels in raw:
        heads.append(Head(name, kind, len(labels), labels, offset))
        offset += len(labels)
    return heads


def is_table6(heads):
    """Whether a layout has every head the nine Table 6 figures need."""
    return {h.name for h in heads} >= set(TABLE6_HEADS)


def only(heads, names):
    """A layout with only the named heads (single-head comparison), offsets renumbered."""
    out, offset = [], 0
    for h in heads:
        if h.name in names:
            out.append(Head(h.name, h.kind, h.size, h.labels, offset))
            offset += h.size
    return out


def width(heads):
    return sum(h.size for h in heads)


_CLASS_LABEL = {"category": "category", "target_unum": "target_unum", "target_index": "target_index",
                "pass_unum": "target_unum", "pass_index": "target_index", "description": "description"}
_PASS_ONLY = ("pass_unum", "pass_index")


def head_targets(data, heads):
    """Per head, the training target (class index, or a float matrix of raw values) and its mask."""
    t = {}
    for h in heads:
        if h.kind == "class":
            label = _CLASS_LABEL[h.name]
            y = data.labels[label].astype(np.int64)
            m = data.masks[label] & (y >= 0) & (y < h.size)
            if h.name in _PASS_ONLY:
                m = m & data.is_pass
            t[h.name] = (np.where(m, y, 0), m)
        elif h.name == "target_pos":
            y = np.stack([data.labels["target_x"], data.labels["target_y"]], 1).astype(np.float32)
            m = data.masks["target_x"] & data.masks["target_y"] & np.isfinite(y).all(1)
            t[h.name] = (np.nan_to_num(y), m)
        elif h.name == "first_kick_angle":
            a = np.radians(data.labels["first_kick_angle"].astype(np.float64))
            y = np.stack([np.cos(a), np.sin(a)], 1).astype(np.float32)
            # A hold's first kick only keeps the ball in reach: its direction says nothing of the
            # decision (std ~100 deg in our data), so the angle is learnt and scored on real kicks.
            m = data.masks["first_kick_angle"] & np.isfinite(y).all(1) & ~data.is_hold
            t[h.name] = (np.nan_to_num(y), m)
        elif h.name == "first_kick_speed":
            y = data.labels["first_kick_speed"].astype(np.float32)[:, None]
            m = data.masks["first_kick_speed"] & np.isfinite(y[:, 0])
            t[h.name] = (np.nan_to_num(y), m)
    return t


class TargetScaler:
    """Standardises the regression targets for training (per output: mean, std of the
    training rows). The exporter folds it into the last layer so files hold raw units."""

    def __init__(self, heads, targets):
        self.shift, self.scale = {}, {}
        for h in heads:
            if h.kind != "regression":
                continue
            y, m = targets[h.name]
            if h.name == "first_kick_angle" or not m.any():   # cos/sin are already in [-1, 1]
                mean, std = np.zeros(h.size), np.ones(h.size)
            else:
                mean, std = y[m].mean(0), y[m].std(0)
                std = np.where(std > 1e-6, std, 1.0)
            self.shift[h.name], self.scale[h.name] = mean.astype(np.float32), std.astype(np.float32)

    def to_dict(self):
        return {k: [self.shift[k].tolist(), self.scale[k].tolist()] for k in self.shift}

    @classmethod
    def from_dict(cls, d):
        s = cls.__new__(cls)
        s.shift = {k: np.asarray(v[0], np.float32) for k, v in d.items()}
        s.scale = {k: np.asarray(v[1], np.float32) for k, v in d.items()}
        return s

    def standardise(self, name, y):
        return (y - self.shift[name]) / self.scale[name]

    def raw(self, name, y):
        return y * self.scale[name] + self.shift[name]


def loss(heads, out, batch_targets):
    """Sum over heads of the mean loss on the rows where the head's label is valid."""
    total = out.new_zeros(())
    parts = {}
    for h in heads:
        y, m = batch_targets[h.name]
        if not bool(m.any()):
            continue
        o = out[:, h.offset:h.offset + h.size][m]
        if h.kind == "class":
            part = F.cross_entropy(o, y[m])
        else:
            part = F.mse_loss(o, y[m])
        parts[h.name] = float(part)
        total = total + part
    return total, parts


def decode(heads, out, scaler):
    """Raw network outputs (numpy) -> per head: class index, or values in raw units."""
    pred = {}
    for h in heads:
        o = out[:, h.offset:h.offset + h.size]
        if h.kind == "class":
            pred[h.name] = o.argmax(1)
        else:
            pred[h.name] = scaler.raw(h.name, o)
    return pred
