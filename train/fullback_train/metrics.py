"""The nine Table 6 figures of a trained net on test rows, and the simple baselines that say
what a figure means: the majority class; the holder himself, the nearest and the most open
teammate for Unum and Index; the holder's body direction for the kick angle; the training
mean (median for speed) for the regressions."""
import numpy as np

from . import heads as H


def angle_error_deg(a, b):
    """|a - b| in degrees on the circle, in [0, 180] (359 and 1 are 2 degrees apart)."""
    d = np.abs((np.asarray(a, np.float64) - np.asarray(b, np.float64)) % 360.0)
    return np.minimum(d, 360.0 - d)


def _acc(pred, y, m):
    return float(100.0 * np.mean(pred[m] == y[m])) if m.any() else float("nan")


def figures(pred, targets, data):
    """Table 6 figures from decoded predictions (heads.decode) against test data."""
    is_pass = data.is_pass
    out = {}
    y, m = targets["category"]
    out["category"] = _acc(pred["category"], y, m)
    y, m = targets["target_unum"]
    out["unum"] = _acc(pred["target_unum"], y, m)
    y, m = targets["pass_unum"]                   # pass rows only: the receiver head
    out["unum_in_passes"] = _acc(pred["pass_unum"], y, m & is_pass)
    y, m = targets["target_index"]
    out["index"] = _acc(pred["target_index"], y, m)
    y, m = targets["pass_index"]
    out["index_in_passes"] = _acc(pred["pass_index"], y, m & is_pass)
    y, m = targets["description"]
    out["description"] = _acc(pred["description"], y, m)
    y, m = targets["target_pos"]
    out["target_position"] = float(np.linalg.norm(pred["target_pos"][m] - y[m], axis=1).mean()) if m.any() else float("nan")
    y, m = targets["first_kick_angle"]
    if m.any():
        p = pred["first_kick_angle"]
        out["first_kick_angle"] = float(angle_error_deg(np.degrees(np.arctan2(p[m, 1], p[m, 0])),
                                                        np.degrees(np.arctan2(y[m, 1], y[m, 0]))).mean())
    else:
        out["first_kick_angle"] = float("nan")
    y, m = targets["first_kick_speed"]
    out["first_kick_speed"] = float(np.abs(pred["first_kick_speed"][m, 0] - y[m, 0]).mean()) if m.any() else float("nan")
    return out


def evaluate(trained, test):
    """Our nine figures for a trained net on test rows."""
    return figures(trained.predict(test.features), H.head_targets(test, trained.heads), test)


_HINT_NAMES = {"holder": "holder himself", "nearest": "nearest teammate", "open": "most open teammate"}


def baselines(train, test):
    """{prediction: {baseline name: figure}} on the test rows (majority etc. from train)."""
    heads = H.make_heads(test)
    tr, te = H.head_targets(train, heads), H.head_targets(test, heads)
    is_pass = test.is_pass
    hints = test.hints
    out = {}

    def majority(name, rows=None):
        y, m = tr[name]
        m = m if rows is None else m & rows
        return np.bincount(y[m]).argmax() if m.any() else 0

    y, m = te["category"]
    out["category"] = {"majority": _acc(np.full(len(y), majority("category")), y, m)}
    y, m = te["description"]
    out["description"] = {"majority": _acc(np.full(len(y), majority("description")), y, m)}
    for key, head, hint_names in (("unum", "target_unum", ("holder_unum", "nearest_unum", "open_unum")),
                                  ("index", "target_index", ("holder_index", "nearest_index", "open_index"))):
        y, m = te[head]
        b_all = {"majority": _acc(np.full(len(y), majority(head)), y, m)}
        b_pass = {"majority": _acc(np.full(len(y), majority(head, train.is_pass)), y, m & is_pass)}
        for hint in hint_names:
            if hint in hints:
                name = _HINT_NAMES[hint.split("_")[0]]
                p = np.asarray(hints[hint], np.int64)
                b_all[name] = _acc(p, y, m)
                b_pass[name] = _acc(p, y, m & is_pass)
        out[key], out[key + "_in_passes"] = b_all, b_pass

    y, m = te["target_pos"]
    ytr, mtr = tr["target_pos"]
    if m.any() and mtr.any():
        mean = ytr[mtr].mean(0)
        out["target_position"] = {"training mean": float(np.linalg.norm(y[m] - mean, axis=1).mean())}
    else:
        out["target_position"] = {}
    y, m = te["first_kick_angle"]
    ytr, mtr = tr["first_kick_angle"]
    b = {}
    if m.any():
        truth = np.degrees(np.arctan2(y[m, 1], y[m, 0]))
        if mtr.any():
            c = ytr[mtr].mean(0)
            b["training mean direction"] = float(angle_error_deg(np.degrees(np.arctan2(c[1], c[0])), truth).mean())
        if "holder_body_deg" in hints:
            body = np.asarray(hints["holder_body_deg"], np.float64)[m]
            known = np.isfinite(body)       # rows where the holder's body direction is unknown do not count
            if known.any():
                b["holder's body direction"] = float(angle_error_deg(body[known], truth[known]).mean())
    out["first_kick_angle"] = b
    y, m = te["first_kick_speed"]
    ytr, mtr = tr["first_kick_speed"]
    out["first_kick_speed"] = ({"training median": float(np.abs(y[m, 0] - np.median(ytr[mtr, 0])).mean())}
                               if m.any() and mtr.any() else {})
    return out


def best_baseline(key, named):
    """(name, figure) of the strongest baseline for a prediction, or (None, nan)."""
    from .paper import HIGHER_IS_BETTER
    items = [(n, v) for n, v in named.items() if v == v]
    if not items:
        return None, float("nan")
    pick = max if HIGHER_IS_BETTER[key] else min
    return pick(items, key=lambda nv: nv[1])
