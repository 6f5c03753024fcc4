"""DatasetSource: a collected dataset read through its own reader, fullback_data (schema.json,
rows, masks, labels, the ten sortings, torn rows), as TrainingData for one sorting and world.

The label codes and class names come from schema.json; the columns the baselines need (each
teammate's distance to the holder, free pass angle, shirt number, the holder flag and body
direction) are looked up by their schema names."""
import numpy as np

from .data import TrainingData, TEAM_SIZE


class DatasetSource:
    def __init__(self, path, max_matches=0):
        try:
            import fullback_data as fd
        except ImportError as e:
            raise ValueError(f"cannot read {path}: the dataset reader train/fullback_data is missing ({e})")
        self.fd = fd
        try:
            self.ds = fd.open_dataset(path)
        except fd.SchemaError as e:
            raise ValueError(str(e))
        if max_matches:
            numbers = sorted({int(f.meta["match"]) for f in self.ds.files if "match" in f.meta})
            keep = set(numbers[:max_matches])
            self.ds.files = [f for f in self.ds.files if int(f.meta.get("match", -1)) in keep]
            self.ds.rows = sum(f.rows for f in self.ds.files)
        if self.ds.rows == 0:
            raise ValueError(f"{path}: no rows")
        self.path = path
        self.schema = self.ds.schema
        self.category_names = tuple(self.schema.label_names("category"))
        self.description_names = tuple(self.schema.label_names("description"))
        meta = self.ds.meta()
        labels = self.ds.labels()
        # Rows with a decision (category "none" would be no kick at all).
        self.keep = labels["category"] != self.category_names.index("none") if "none" in self.category_names \
            else np.ones(self.ds.rows, bool)
        self.match = meta["match"].astype(np.int64)[self.keep]
        self.labels_raw = {k: np.asarray(v)[self.keep] for k, v in labels.items()}
        self.has_truth = any(f.truth for f in self.ds.files)
        self.truth_rows = np.concatenate([np.full(f.rows, bool(f.truth)) for f in self.ds.files])[self.keep]
        self._shift = self.schema.shift.astype(np.float32)
        self._scale = self.schema.scale.astype(np.float32)
        self._slot_uniform = all(
            (blk == blk[0]).all()
            for team in ("ours", "theirs")
            for v in (self.schema.shift, self.schema.scale)
            for blk in [v[slice(self.schema.team_block(team)[0],
                                self.schema.team_block(team)[0] + TEAM_SIZE * self.schema.team_block(team)[1])]
                        .reshape(TEAM_SIZE, -1)])
        self._cache = {}

    def fingerprint(self, world):
        """What load(any sorting, world) would hold (pipeline.fingerprint), without loading;
        None when the world is not in the dataset."""
        if world == "fullstate" and not self.has_truth:
            return None
        rows = self.truth_rows if world == "fullstate" else np.ones(len(self.match), bool)
        return {"rows": int(rows.sum()), "matches": int(len(np.unique(self.match[rows]))),
                "features": int(self.schema.feature_count), "schema": self.schema.hash}

    def describe(self):
        return (f"{self.path}: {int(self.keep.sum())} rows with a decision from {len(np.unique(self.match))} matches, "
                f"schema {self.schema.hash}, {self.ds.dropped_torn_rows} torn rows dropped")

    def _canonical(self, world):
        """(raw, normalised) canonical-slot features of a world, read and normalised once."""
        if world not in self._cache:
            raw = np.ascontiguousarray(self.ds.features(truth=world == "fullstate")[self.keep])
            norm = np.empty(raw.shape, np.float32)
            for i in range(0, len(raw), 16384):       # float32, in chunks: the schema's x' = (x - shift) * scale
                block = (raw[i:i + 16384] - self._shift) * self._scale
                np.nan_to_num(block, copy=False, nan=0.0)
                norm[i:i + 16384] = block
            self._cache[world] = (raw, norm)
        return self._cache[world]

    def _orders(self, raw, sorting):
        """Per team, (N, 11): the canonical slot at each position (fullback_data.sort_order,
        the C++ rule), computed from the raw values."""
        return {team: self.fd.sort_order(self.schema, raw, team, sorting) for team in ("ours", "theirs")}

    def _sorted(self, features, orders):
        """`features` (canonical slots) with both teams' slot blocks in sorted order."""
        out = features.copy()
        rows = np.arange(len(features))[:, None]
        for team, order in orders.items():
            begin, width = self.schema.team_block(team)
            span = slice(begin, begin + TEAM_SIZE * width)
            out[:, span] = features[:, span].reshape(len(features), TEAM_SIZE, width)[rows, order].reshape(len(features), -1)
        return out

    def raw_features(self, sorting, world):
        raw, _ = self._canonical(world)
        return self._sorted(raw, self._orders(raw, sorting))

    def load(self, sorting, world):
        """TrainingData for one sorting and world ("noisy": WM rows; "fullstate": the truth
        rows), or None when the dataset has no truth."""
        if world == "fullstate" and not self.has_truth:
            return None
        raw_canonical, norm_canonical = self._canonical(world)
        orders = self._orders(raw_canonical, sorting)
        # Normalising commutes with sorting when every slot of a team has the same shift and
        # scale per feature (checked in __init__); then one normalisation serves all sortings.
        if self._slot_uniform:
            x = self._sorted(norm_canonical, orders)
        else:
            x = self.schema.normalise(self._sorted(raw_canonical, orders))
        lab = self.labels_raw
        target_unum = lab["target_unum"].astype(np.int64)
        index = self.fd.target_index(self.schema, raw_canonical, sorting, target_unum)
        labels = {"category": lab["category"], "target_unum": target_unum - 1, "target_index": index,
                  "description": lab["description"]}
        for k in ("target_x", "target_y", "first_kick_angle", "first_kick_speed"):
            labels[k] = lab[k].astype(np.float64)
        masks = {"target_unum": (target_unum >= 1) & (target_unum <= TEAM_SIZE), "target_index": index >= 0}
        masks.update({k: np.isfinite(labels[k]) for k in ("target_x", "target_y", "first_kick_angle", "first_kick_speed")})
        rows = self.truth_rows if world == "fullstate" else np.ones(len(x), bool)
        data = TrainingData(x, list(self.schema.feature_names), labels, masks, self.match, sorting, world,
                            self.schema.hash, self.category_names, self.description_names,
                            self.hints(raw_canonical, orders["ours"]), self.path)
        return data if rows.all() else data.subset(np.flatnonzero(rows))

    def hints(self, raw, order):
        """What the baselines need, per row, from the raw features and the teammates' sorted
        order: the holder's, the nearest and the most open teammate's shirt number (0-based
        class) and position after sorting, and the holder's body direction (deg)."""
        s = self.schema
        sorted_rows = np.arange(len(raw))[:, None]
        col = lambda f: raw[:, [s.slot_feature("ours", i, f) for i in range(TEAM_SIZE)]].astype(np.float64)[sorted_rows, order]
        present = col("m_present") > 0.5
        kicker = present & (col("is_kicker") > 0.5)
        has_kicker = kicker.any(1)
        holder = np.argmax(kicker, 1)
        mates = present & ~kicker
        r = np.where(mates & np.isfinite(col("r")), col("r"), np.inf)
        free = np.where(mates & np.isfinite(col("free_pass_angle")), col("free_pass_angle"), -np.inf)
        nearest, opened = np.argmin(r, 1), np.argmax(free, 1)
        unum = np.where((col("m_unum") > 0.5) & present, np.nan_to_num(col("unum"), nan=0), 0).astype(np.int64)
        rows = np.arange(len(raw))
        pick = lambda pos, ok: np.where(ok, pos, -1)
        as_class = lambda pos, ok: np.where(ok & (unum[rows, pos] >= 1), unum[rows, pos] - 1, -1)
        ok_near, ok_open = np.isfinite(r[rows, nearest]), np.isfinite(free[rows, opened])
        body = np.where(has_kicker & (col("m_body")[rows, holder] > 0.5), col("body")[rows, holder], np.nan)
        return {"holder_unum": as_class(holder, has_kicker), "nearest_unum": as_class(nearest, ok_near),
                "open_unum": as_class(opened, ok_open), "holder_index": pick(holder, has_kicker),
                "nearest_index": pick(nearest, ok_near), "open_index": pick(opened, ok_open),
                "holder_body_deg": body}
