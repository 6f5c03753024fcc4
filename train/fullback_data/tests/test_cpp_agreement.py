"""C++ and Python agree: on 10,000 random scenes every sorting gives the same order and the same
TargetIndex, and the rows the C++ DatasetWriter wrote read back value for value (a torn row
dropped and counted). The scenes come from tests/features/features_dump (ctest
fullback_data_python runs it and sets FULLBACK_FEATURES_DUMP)."""
import os
import unittest

import numpy as np

import fullback_data as fd

DUMP = os.environ.get("FULLBACK_FEATURES_DUMP", "")


@unittest.skipUnless(DUMP and os.path.isdir(DUMP), "set FULLBACK_FEATURES_DUMP to a features_dump directory")
class CppAgreement(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.schema = fd.load_schema(os.path.join(DUMP, "ds"))
        cls.scenes = np.load(os.path.join(DUMP, "scenes.npy"))
        cls.orders = np.load(os.path.join(DUMP, "orders.npy")).astype(np.int64)
        cls.targets = np.load(os.path.join(DUMP, "targets.npy")).astype(np.int64)

    def test_ten_thousand_scenes(self):
        self.assertGreaterEqual(len(self.scenes), 10000)
        self.assertEqual(self.scenes.shape[1], self.schema.feature_count)

    def test_every_sorting_gives_the_cpp_order(self):
        n = len(self.scenes)
        cpp = self.orders.reshape(n, len(fd.SORTINGS), 2, fd.sorting.TEAM_SIZE)
        for k, name in enumerate(fd.SORTINGS):
            for t, team in enumerate(("ours", "theirs")):
                py = fd.sort_order(self.schema, self.scenes, team, name)
                bad = np.nonzero((py != cpp[:, k, t]).any(axis=1))[0]
                self.assertEqual(len(bad), 0, f"{name} {team}: {len(bad)} scenes differ, first {bad[:5]}: "
                                 f"python {py[bad[:1]]} c++ {cpp[bad[:1], k, t]}")

    def test_target_index_agrees(self):
        for k, name in enumerate(fd.SORTINGS):
            py = fd.target_index(self.schema, self.scenes, name, self.targets[:, 0])
            np.testing.assert_array_equal(py, self.targets[:, 1 + k], err_msg=name)

    def test_apply_sorting_moves_the_blocks_of_the_order(self):
        f = self.scenes[:500]
        s = fd.apply_sorting(self.schema, f, "afc_fk")
        order = fd.sort_order(self.schema, f, "ours", "afc_fk")
        begin, width = self.schema.team_block("ours")
        for r in range(0, 500, 37):
            for i in range(11):
                a = s[r, begin + i * width: begin + (i + 1) * width]
                b = f[r, begin + order[r, i] * width: begin + (order[r, i] + 1) * width]
                np.testing.assert_array_equal(a, b)

    def test_writer_rows_read_back_value_for_value(self):
        ds = fd.open_dataset(os.path.join(DUMP, "ds"))
        expected = np.load(os.path.join(DUMP, "expected.npy"))
        self.assertEqual(ds.dropped_torn_rows, 1, "the dump appends a partial row to one file")
        self.assertEqual(ds.rows, len(expected))
        got = ds.matrix()
        np.testing.assert_array_equal(got, expected)  # NaN == NaN for assert_array_equal
        truth = ds.features(truth=True)
        b = ds.schema.feature_begin
        np.testing.assert_array_equal(truth, expected[:, b:b + ds.schema.feature_count])
        self.assertTrue((ds.opponents() == "DumpOpp").all())
        labels = ds.labels("unum")
        np.testing.assert_array_equal(labels["category"], expected[:, ds.schema.index("label.category")].astype(np.int64))
        self.assertEqual(set(ds.meta()["match"].tolist()), {3.0})


if __name__ == "__main__":
    unittest.main()


BIN = os.environ.get("FULLBACK_DATASET_BIN", "")


@unittest.skipUnless(DUMP and BIN and os.path.exists(BIN), "set FULLBACK_FEATURES_DUMP and FULLBACK_DATASET_BIN")
class CommandLine(unittest.TestCase):
    """fullback-dataset info / export-csv on the C++ writer's dataset agree with this reader."""

    def run_tool(self, *args):
        import subprocess
        return subprocess.run([BIN, *args], capture_output=True, text=True, check=False)

    def test_info_counts_rows_and_the_torn_row(self):
        ds = fd.open_dataset(os.path.join(DUMP, "ds"))
        r = self.run_tool("info", os.path.join(DUMP, "ds"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"rows:      {ds.rows} in {len(ds.files)} files, 1 matches", r.stdout)
        self.assertIn("torn rows dropped: 1", r.stdout)
        self.assertIn("NaN where the mask says known: 0", r.stdout)

    def test_export_csv_holds_the_same_values(self):
        import csv
        import tempfile
        ds = fd.open_dataset(os.path.join(DUMP, "ds"))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "rows.csv")
            r = self.run_tool("export-csv", os.path.join(DUMP, "ds"), out, "--rows", "50")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(out, newline="") as f:
                rows = list(csv.reader(f))
        self.assertEqual(rows[0], ["opponent"] + ds.schema.names)
        self.assertEqual(len(rows), 51)
        got = np.array([[float(v) for v in row[1:]] for row in rows[1:]], dtype=np.float32)
        np.testing.assert_array_equal(got, ds.matrix()[:50])

    def test_another_schema_is_refused_naming_the_field(self):
        import shutil
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            d = os.path.join(tmp, "ds")
            shutil.copytree(os.path.join(DUMP, "ds"), d)
            p = os.path.join(d, "schema.json")
            with open(p) as f:
                text = f.read()
            with open(p, "w") as f:
                f.write(text.replace('"name": "op4.body"', '"name": "op4.heading"'))
            r = self.run_tool("info", d)
        self.assertEqual(r.returncode, 1)
        self.assertIn("column 'op4.body'", r.stderr)
