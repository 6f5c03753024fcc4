"""The ten sortings of Table 4, vectorised over rows. Same keys and tie rule as the C++
(sdk/src/features/sorting.cpp): keys in double precision from the stored float32 values,
ascending, ties by canonical slot, empty slots last; the *_fk variants put the holder first
(teammates only)."""
import numpy as np

SORTINGS = ("x", "x_fk", "unum", "unum_fk", "afc", "afc_fk", "ak", "ak_fk", "akg", "akg_fk")
TEAM_SIZE = 11


def _check(sorting):
    if sorting not in SORTINGS:
        raise ValueError(f"unknown sorting {sorting!r} (one of {', '.join(SORTINGS)})")
    return SORTINGS.index(sorting)


def _dir360(dx, dy):
    """Direction of (dx, dy) in degrees, [0, 360); 0 for the zero vector."""
    with np.errstate(invalid="ignore"):
        a = np.arctan2(dy, dx) * (180.0 / np.pi)
        a = np.where(a < 0.0, a + 360.0, a)
    return np.where((dx == 0.0) & (dy == 0.0), 0.0, a)


def _slot_cols(schema, team, feature):
    return [schema.slot_feature(team, s, feature) for s in range(TEAM_SIZE)]


def sort_order(schema, features, team, sorting):
    """(N, 11) int array: order[r, i] is the canonical slot placed at position i in row r.
    `features`: (N, F) or (F,) feature blocks (the schema's features section), raw values."""
    code = _check(sorting)
    if team not in ("ours", "theirs"):
        raise ValueError(f"team must be 'ours' or 'theirs', got {team!r}")
    f = np.atleast_2d(np.asarray(features))
    base, fk = code // 2, code % 2 == 1 and team == "ours"
    present = f[:, _slot_cols(schema, team, "m_present")] > 0.5
    x = f[:, _slot_cols(schema, team, "x")].astype(np.float64)
    y = f[:, _slot_cols(schema, team, "y")].astype(np.float64)
    # The holder: the first present teammate slot with is_kicker set.
    tm_present = f[:, _slot_cols(schema, "ours", "m_present")] > 0.5
    is_kicker = tm_present & (f[:, _slot_cols(schema, "ours", "is_kicker")] > 0.5)
    has_kicker = is_kicker.any(axis=1)
    first = np.argmax(is_kicker, axis=1)
    rows = np.arange(len(f))
    kx = np.where(has_kicker, f[rows, np.array(_slot_cols(schema, "ours", "x"))[first]].astype(np.float64), 0.0)
    ky = np.where(has_kicker, f[rows, np.array(_slot_cols(schema, "ours", "y"))[first]].astype(np.float64), 0.0)
    if base == 0:
        key = -x
    elif base == 1:
        known = f[:, _slot_cols(schema, team, "m_unum")] > 0.5
        key = np.where(known, f[:, _slot_cols(schema, team, "unum")].astype(np.float64), 1e9)
    elif base == 2:
        key = _dir360(0.0 - x, 0.0 - y)
    elif base == 3:
        key = _dir360(kx[:, None] - x, ky[:, None] - y)
    else:
        goal_x = 52.5 if team == "ours" else -52.5
        key = _dir360(goal_x - x, 0.0 - y)
    key = np.where(present, key, 0.0)
    group = np.where(present, 1, 2)
    if fk:
        group = np.where(is_kicker, 0, group)
    slot = np.broadcast_to(np.arange(TEAM_SIZE), key.shape)
    return np.lexsort((slot, key, group), axis=-1)


def apply_sorting(schema, features, sorting):
    """A copy of (N, F) feature blocks with both teams' slot blocks in sorted order."""
    f = np.atleast_2d(np.asarray(features))
    out = f.copy()
    rows = np.arange(len(f))[:, None]
    for team in ("ours", "theirs"):
        begin, width = schema.team_block(team)
        order = sort_order(schema, f, team, sorting)
        blocks = f[:, begin:begin + TEAM_SIZE * width].reshape(len(f), TEAM_SIZE, width)
        out[:, begin:begin + TEAM_SIZE * width] = blocks[rows, order].reshape(len(f), TEAM_SIZE * width)
    return out


def target_index(schema, features, sorting, target_unum):
    """(N,) int: the position after sorting of the teammate slot holding target_unum; -1 when
    no slot holds that number (or the target is 0)."""
    f = np.atleast_2d(np.asarray(features))
    order = sort_order(schema, f, "ours", sorting)
    rows = np.arange(len(f))[:, None]
    present = (f[:, _slot_cols(schema, "ours", "m_present")] > 0.5) & (f[:, _slot_cols(schema, "ours", "m_unum")] > 0.5)
    unum = np.where(present, np.nan_to_num(f[:, _slot_cols(schema, "ours", "unum")], nan=-1.0), -1.0)
    sorted_unum = unum[rows, order].astype(np.int64)
    t = np.broadcast_to(np.asarray(target_unum, dtype=np.int64).reshape(-1, 1), (len(f), 1))
    hit = (sorted_unum == t) & (t >= 1) & (t <= TEAM_SIZE)
    return np.where(hit.any(axis=1), np.argmax(hit, axis=1), -1)
