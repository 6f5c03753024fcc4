"""The reader on small datasets written here with numpy: schema.json read (never a column list of
ours), torn rows dropped and counted, missing values, normalisation, a foreign schema refused."""
import json
import os
import shutil
import tempfile
import unittest

import numpy as np

import fullback_data as fd


def tiny_schema():
    """A hand-made schema in the C++ format: 2 meta, a global block of 1 value + 1 mask, 11 + 11
    slots (teammate: m_present, unum, m_unum, x, y, is_kicker; opponent: m_present, unum, m_unum,
    x, y), 2 labels. Only for these tests: real ones are written by the C++ side."""
    cols = [{"name": "meta.match", "feature": "match", "section": "meta", "shift": 0, "scale": 1},
            {"name": "meta.cycle", "feature": "cycle", "section": "meta", "shift": 0, "scale": 1}]
    feats = [{"name": "ball_x", "feature": "ball_x", "shift": 0, "scale": 0.5},
             {"name": "m_ball_pos", "feature": "m_ball_pos", "shift": 0, "scale": 1, "kind": "mask"}]
    for prefix, extra in (("tm", ["is_kicker"]), ("op", [])):
        for s in range(11):
            for f in ["m_present", "unum", "m_unum", "x", "y"] + extra:
                feats.append({"name": f"{prefix}{s + 1}.{f}", "feature": f, "shift": 1.0 if f == "x" else 0.0,
                              "scale": 2.0 if f == "x" else 1.0, "kind": "mask" if f.startswith("m_") else "value",
                              "team": "ours" if prefix == "tm" else "theirs", "slot": s})
    labels = [{"name": "label.category", "feature": "category", "section": "label", "shift": 0, "scale": 1},
              {"name": "label.target_unum", "feature": "target_unum", "section": "label", "shift": 0, "scale": 1}]
    for c in feats:
        c["section"] = "feature"
    columns = cols + feats + labels
    return {"format": "fullback-dataset", "version": 1, "hash": "0123456789abcdef", "dtype": "<f4",
            "row_width": len(columns),
            "sections": {"meta": [0, 2], "features": [2, len(feats)], "labels": [2 + len(feats), 2]},
            "slots": {"per_team": 11, "teammates": {"begin": 4, "width": 6}, "opponents": {"begin": 4 + 66, "width": 5}},
            "missing": {"value": "nan", "mask_known": 1, "mask_missing": 0, "after_normalisation": 0},
            "sortings": list(fd.SORTINGS), "labels": {"category": ["none", "hold", "dribble", "pass", "shoot", "clear"],
                                                      "description": ["none"]},
            "play_modes": ["before_kick_off"], "columns": columns}


class Reader(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        with open(os.path.join(self.dir, "schema.json"), "w") as f:
            json.dump(tiny_schema(), f)
        self.schema = fd.load_schema(self.dir)

    def tearDown(self):
        shutil.rmtree(self.dir)

    def row(self, cycle, kicker_unum, players):
        s = self.schema
        r = np.full(s.row_width, np.nan, dtype=np.float32)
        r[s.index("meta.match")] = 1
        r[s.index("meta.cycle")] = cycle
        r[s.index("ball_x")] = 4.0
        r[s.index("m_ball_pos")] = 1
        for team in ("tm", "op"):
            for slot in range(11):
                for m in ("m_present", "m_unum"):
                    r[s.index(f"{team}{slot + 1}.{m}")] = 0
        for unum, (x, y) in players.items():
            p = f"tm{unum}."
            r[s.index(p + "m_present")] = 1
            r[s.index(p + "m_unum")] = 1
            r[s.index(p + "unum")] = unum
            r[s.index(p + "x")] = x
            r[s.index(p + "y")] = y
            r[s.index(p + "is_kicker")] = 1.0 if unum == kicker_unum else 0.0
        r[s.index("label.category")] = 3
        r[s.index("label.target_unum")] = 9
        return r

    def write(self, name, rows, torn=0):
        path = os.path.join(self.dir, name)
        np.save(path, np.stack(rows).astype("<f4"))
        if torn:
            with open(path, "ab") as f:
                f.write(b"\0" * torn)
        return path

    def test_reads_rows_labels_and_sorts(self):
        rows = [self.row(10 + i, 5, {5: (0.0, 0.0), 9: (30.0, 1.0), 3: (-20.0, 2.0)}) for i in range(3)]
        self.write("A-m1-l-5.npy", rows)
        ds = fd.open_dataset(self.dir)
        self.assertEqual(ds.rows, 3)
        self.assertEqual(ds.dropped_torn_rows, 0)
        np.testing.assert_array_equal(ds.meta()["cycle"], [10, 11, 12])
        self.assertEqual(ds.schema.label_names("category")[ds.labels()["category"][0]], "pass")
        order = fd.sort_order(ds.schema, ds.features(), "ours", "x")
        np.testing.assert_array_equal(order[0, :3], [8, 4, 2])  # #9, #5, #3; empty slots after
        self.assertEqual(list(order[0, 3:]), [0, 1, 3, 5, 6, 7, 9, 10])
        np.testing.assert_array_equal(fd.sort_order(ds.schema, ds.features(), "ours", "x_fk")[0, :3], [4, 8, 2])
        np.testing.assert_array_equal(ds.labels("x")["target_index"], [0, 0, 0])
        np.testing.assert_array_equal(ds.labels("unum")["target_index"], [2, 2, 2])

    def test_label_classes_map_codes_to_the_callers_names(self):
        self.write("A-m1-l-5.npy", [self.row(1, 5, {5: (0.0, 0.0)})])
        ds = fd.open_dataset(self.dir)
        np.testing.assert_array_equal(ds.label_classes("category", ("hold", "dribble", "pass", "shoot")), [2])
        np.testing.assert_array_equal(ds.label_classes("category", ("hold", "shoot")), [-1])

    def test_torn_last_row_is_dropped_and_counted(self):
        rows = [self.row(i, 5, {5: (0.0, 0.0)}) for i in range(4)]
        self.write("A-m1-l-5.npy", rows, torn=12)
        self.write("A-m1-l-6.npy", rows[:2])
        ds = fd.open_dataset(self.dir)
        self.assertEqual(ds.rows, 6)
        self.assertEqual(ds.dropped_torn_rows, 1)
        self.assertIn("dropped 1 torn rows", ds.summary())
        self.assertEqual(ds.matrix().shape, (6, self.schema.row_width))

    def test_normalisation_and_missing(self):
        self.write("A-m1-l-5.npy", [self.row(1, 5, {5: (3.0, 0.0)})])
        ds = fd.open_dataset(self.dir)
        raw = ds.features()
        xn = ds.schema.normalise(raw)
        i = ds.schema.feature_index("tm5.x")
        self.assertEqual(xn[0, i], (3.0 - 1.0) * 2.0)
        self.assertEqual(xn[0, ds.schema.feature_index("ball_x")], 2.0)
        j = ds.schema.feature_index("tm4.x")
        self.assertTrue(np.isnan(raw[0, j]), "an empty slot is NaN, not a number")
        self.assertEqual(xn[0, j], 0.0)

    def test_foreign_or_broken_schema_is_refused(self):
        self.write("A-m1-l-5.npy", [self.row(1, 5, {5: (0.0, 0.0)})])
        with self.assertRaises(fd.SchemaError):
            fd.open_dataset(self.dir, expect_hash="ffffffffffffffff")
        with open(os.path.join(self.dir, "schema.json"), "w") as f:
            f.write("{\n  \"format\": \n")
        with self.assertRaisesRegex(fd.SchemaError, r"schema.json:3:"):
            fd.open_dataset(self.dir)
        os.remove(os.path.join(self.dir, "schema.json"))
        with self.assertRaisesRegex(fd.SchemaError, "missing"):
            fd.open_dataset(self.dir)

    def test_command_line_summary(self):
        import contextlib
        import io
        from fullback_data.__main__ import main
        self.write("A-m1-l-5.npy", [self.row(1, 5, {5: (0.0, 0.0)}), self.row(2, 5, {5: (0.0, 0.0)})])
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertEqual(main([self.dir]), 0)
        self.assertIn("2 rows in 1 files", out.getvalue())
        self.assertIn("category: pass 100.0%", out.getvalue())
        self.assertIn("tm.m_unum", out.getvalue())
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            self.assertEqual(main([os.path.join(self.dir, "nothing")]), 1)
        self.assertIn("missing", err.getvalue())

    def test_unknown_sorting_is_an_error(self):
        self.write("A-m1-l-5.npy", [self.row(1, 5, {5: (0.0, 0.0)})])
        ds = fd.open_dataset(self.dir)
        with self.assertRaisesRegex(ValueError, "unknown sorting 'X'"):
            ds.features(sorting="X")


if __name__ == "__main__":
    unittest.main()
