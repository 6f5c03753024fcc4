"""The paper's Table 6 (Cyrus 2021 TDP): its nine predictions, its ten sortings in its column
order, and its own figures, printed beside ours in every report."""

# Sorting names as they are spelled in files and TOML, in the paper's column order.
SORTINGS = ("x", "x_fk", "unum", "unum_fk", "akg", "akg_fk", "ak", "ak_fk", "afc", "afc_fk")

SORTING_TITLES = {
    "x": "X", "x_fk": "X_FK", "unum": "Unum", "unum_fk": "Unum_FK", "akg": "AKG",
    "akg_fk": "AKG_FK", "ak": "AK", "ak_fk": "AK_FK", "afc": "AFC", "afc_fk": "AFC_FK",
}

# (key, title in Table 6, kind, unit, higher_is_better)
PREDICTIONS = (
    ("category", "Category", "Classification", "%", True),
    ("unum", "Unum", "Classification", "%", True),
    ("unum_in_passes", "Unum in Passes", "Classification", "%", True),
    ("index", "Index", "Classification", "%", True),
    ("index_in_passes", "Index in Passes", "Classification", "%", True),
    ("description", "Description", "Classification", "%", True),
    ("target_position", "TargetPosition", "Regression", "m", False),
    ("first_kick_angle", "FirstKickAngle", "Regression", "deg", False),
    ("first_kick_speed", "FirstKickSpeed", "Regression", "m/cycle", False),
)

PREDICTION_KEYS = tuple(p[0] for p in PREDICTIONS)
HIGHER_IS_BETTER = {p[0]: p[4] for p in PREDICTIONS}
UNITS = {p[0]: p[3] for p in PREDICTIONS}
TITLES = {p[0]: p[1] for p in PREDICTIONS}

_ROWS = {
    "category": (76.55, 77.23, 76.69, 77.37, 76.09, 76.61, 76.08, 76.63, 76.03, 76.41),
    "unum": (57.22, 57.71, 60.57, 60.39, 56.17, 56.48, 56.22, 56.93, 56.7, 57.31),
    "unum_in_passes": (57.87, 58.04, 61.80, 62.51, 57.27, 57.71, 57.07, 57.49, 57.70, 57.20),
    "index": (58.89, 60.20, 60.22, 60.84, 57.79, 58.45, 57.08, 58.66, 56.51, 58.57),
    "index_in_passes": (58.49, 59.73, 61.79, 62.01, 58.58, 58.13, 58.72, 58.42, 57.39, 57.06),
    "description": (71.62, 72.12, 71.31, 71.53, 71.36, 71.34, 71.32, 71.58, 71.70, 71.49),
    "target_position": (2.44, 2.43, 2.59, 2.38, 2.50, 2.42, 2.79, 2.41, 2.29, 2.59),
    "first_kick_angle": (5.14, 6.51, 5.22, 6.58, 6.65, 7.30, 5.11, 5.36, 7.34, 5.14),
    "first_kick_speed": (0.041, 0.054, 0.043, 0.054, 0.055, 0.06, 0.042, 0.044, 0.061, 0.042),
}

# PAPER[prediction][sorting] -> the paper's figure.
PAPER = {key: dict(zip(SORTINGS, row)) for key, row in _ROWS.items()}


def paper_best(key):
    """The paper's best figure for a prediction and the sorting it was reached with."""
    row = PAPER[key]
    pick = max if HIGHER_IS_BETTER[key] else min
    sorting = pick(row, key=row.get)
    return row[sorting], sorting


def better(key, ours, theirs):
    """True when our figure beats theirs (accuracy higher, error lower)."""
    return ours > theirs if HIGHER_IS_BETTER[key] else ours < theirs
