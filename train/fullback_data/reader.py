"""Reading a dataset directory: schema.json, the players' .npy row files (and .truth.npy),
dropping a torn last row with a count."""
import glob
import json
import os
from dataclasses import dataclass, field

import numpy as np

from .schema import SchemaError, load_schema
from .sorting import apply_sorting, target_index


@dataclass
class DatasetFile:
    path: str
    rows: int                 # complete rows used
    header_rows: int          # rows the .npy header announces (fewer after a kill mid-batch)
    torn_bytes: int           # bytes of a partial last row, dropped
    offset: int               # where the rows start
    truth: str = ""           # the .truth.npy beside, "" when none
    truth_offset: int = 0
    meta: dict = field(default_factory=dict)

    @property
    def opponent(self):
        return self.meta.get("opponent", "")


def _npy_layout(path, width):
    """(header rows, columns, data offset, complete rows, torn bytes) of a '<f4' 2-D .npy."""
    with open(path, "rb") as f:
        major, _ = np.lib.format.read_magic(f)
        if major == 1:
            shape, fortran, dtype = np.lib.format.read_array_header_1_0(f)
        else:
            shape, fortran, dtype = np.lib.format.read_array_header_2_0(f)
        offset = f.tell()
    if dtype != np.dtype("<f4") or fortran or len(shape) != 2:
        raise SchemaError(f"{path}: expected a little-endian float32 C-order matrix, got {dtype} {shape}")
    if shape[1] != width:
        raise SchemaError(f"{path}: {shape[1]} columns, the schema says {width}")
    data = os.path.getsize(path) - offset
    row_bytes = width * 4
    return shape[0], shape[1], offset, data // row_bytes, data % row_bytes


def read_npy_rows(path, width, rows=None, offset=None):
    """The complete rows of a row file as a read-only (n, width) float32 memmap."""
    if rows is None or offset is None:
        _, _, offset, rows, _ = _npy_layout(path, width)
    if rows == 0:
        return np.zeros((0, width), dtype=np.float32)
    return np.memmap(path, dtype="<f4", mode="r", offset=offset, shape=(rows, width))


class Dataset:
    """A dataset directory. `expect_hash`: refuse another schema (the first difference named)."""

    def __init__(self, path, expect_hash=None):
        self.path = path
        self.schema = load_schema(path)
        if expect_hash is not None and self.schema.hash != expect_hash:
            raise SchemaError(f"{self.schema.path}: schema {self.schema.hash}, expected {expect_hash}")
        width = self.schema.row_width
        fwidth = self.schema.feature_count
        self.files = []
        for p in sorted(glob.glob(os.path.join(path, "*.npy"))):
            if p.endswith(".truth.npy"):
                continue
            header_rows, _, offset, rows, torn = _npy_layout(p, width)
            stem = p[:-4]
            df = DatasetFile(p, rows, header_rows, torn, offset)
            if os.path.exists(stem + ".truth.npy"):
                _, _, toff, trows, _ = _npy_layout(stem + ".truth.npy", fwidth)
                df.truth, df.truth_offset = stem + ".truth.npy", toff
                df.rows = min(df.rows, trows)
            if os.path.exists(stem + ".meta.json"):
                try:
                    with open(stem + ".meta.json", encoding="utf-8") as f:
                        df.meta = json.load(f)
                except (OSError, json.JSONDecodeError):
                    df.meta = {}
            self.files.append(df)
        self.rows = sum(f.rows for f in self.files)
        self.dropped_torn_rows = sum(1 for f in self.files if f.torn_bytes > 0)
        self.recovered_rows = sum(max(0, f.rows - f.header_rows) for f in self.files)
        self._cache = {}

    def __len__(self):
        return self.rows

    def summary(self):
        return (f"{self.path}: {self.rows} rows in {len(self.files)} files, schema {self.schema.hash}; "
                f"dropped {self.dropped_torn_rows} torn rows")

    def matrix(self, truth=False):
        """All rows: (N, row_width) float32, or with truth=True the (N, features) truth rows
        (NaN rows where a file has no truth)."""
        key = "truth" if truth else "rows"
        if key not in self._cache:
            width = self.schema.feature_count if truth else self.schema.row_width
            parts = []
            for f in self.files:
                if truth:
                    if f.truth:
                        parts.append(np.asarray(read_npy_rows(f.truth, width, f.rows, f.truth_offset)))
                    else:
                        parts.append(np.full((f.rows, width), np.nan, dtype=np.float32))
                else:
                    parts.append(np.asarray(read_npy_rows(f.path, width, f.rows, f.offset)))
            self._cache[key] = np.concatenate(parts) if parts else np.zeros((0, width), dtype=np.float32)
        return self._cache[key]

    def features(self, sorting=None, truth=False, normalised=False):
        """(N, F) feature blocks: from the WM rows, or from the FWM truth file; sorted per team
        by `sorting` (None: canonical slots); raw values unless normalised."""
        if truth:
            f = self.matrix(truth=True)
        else:
            b = self.schema.feature_begin
            f = self.matrix()[:, b:b + self.schema.feature_count]
        if sorting is not None:
            f = apply_sorting(self.schema, f, sorting)
        return self.schema.normalise(f) if normalised else f

    def _section(self, name):
        b, n = self.schema.sections[name]
        m = self.matrix()
        return {c["feature"]: m[:, b + i] for i, c in enumerate(self.schema.columns[b:b + n])}

    def meta(self):
        """name -> (N,) array of the meta columns ('match', 'side', 'unum', 'cycle', ...)."""
        return self._section("meta")

    def labels(self, sorting=None):
        """name -> (N,) array: category, target_unum, description (codes: schema.label_names),
        target_x, target_y, first_kick_angle, first_kick_speed; with a sorting also
        target_index (-1: the target has no slot)."""
        out = self._section("labels")
        for k in ("category", "target_unum", "description"):
            if k in out:
                out[k] = out[k].astype(np.int64)
        if sorting is not None:
            out["target_index"] = target_index(self.schema, self.features(), sorting, out["target_unum"])
        return out

    def label_classes(self, label, names):
        """A coded label ('category', 'description') as 0-based indices into `names` (e.g. the
        contract's ("hold", "dribble", "pass", "shoot")); -1 where the stored value's name is not
        in `names` (a clearance, say)."""
        stored = self.schema.label_names(label)
        lut = np.array([names.index(n) if n in names else -1 for n in stored], dtype=np.int64)
        codes = self.labels()[label]
        return np.where((codes >= 0) & (codes < len(lut)), lut[np.clip(codes, 0, len(lut) - 1)], -1)

    def opponents(self):
        """(N,) array of the opponent team name of each row."""
        return np.concatenate([np.full(f.rows, f.opponent, dtype=object) for f in self.files]) if self.files \
            else np.zeros(0, dtype=object)


def open_dataset(path, expect_hash=None):
    return Dataset(path, expect_hash)
