import csv
import io
import json
import os
import tempfile
import unittest

import torch

from fullback_train import report, synthetic
from fullback_train.export import WeightsFile
from fullback_train.model import TrainConfig
from fullback_train.paper import PAPER, SORTINGS, paper_best, better
from fullback_train.pipeline import run_table6, load_trained, run_name
from fullback_train.progress import Progress

TINY = TrainConfig(hidden=(8,), max_epochs=2, patience=2, batch=256)


class Paper(unittest.TestCase):
    def test_best_figures_are_the_issue_bar(self):
        self.assertEqual(paper_best("category"), (77.37, "unum_fk"))
        self.assertEqual(paper_best("unum"), (60.57, "unum"))
        self.assertEqual(paper_best("target_position"), (2.29, "afc"))
        self.assertEqual(paper_best("first_kick_angle"), (5.11, "ak"))
        self.assertEqual(paper_best("first_kick_speed"), (0.041, "x"))
        self.assertTrue(better("category", 80, 77.37) and better("target_position", 2.0, 2.29))


class Table6(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        torch.set_num_threads(1)
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = cls.tmp.name
        cls.log = io.StringIO()
        cls.source = synthetic.SyntheticSource(rows=1200, matches=10, features=30)
        cls.results = run_table6(cls.source, cls.out, ["unum", "x_fk"], ["noisy", "fullstate"], TINY,
                                 log=lambda t: cls.log.write(t + "\n"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_every_run_has_result_and_weights(self):
        self.assertEqual(set(self.results), {(w, s) for w in ("noisy", "fullstate") for s in ("unum", "x_fk")})
        for (w, s) in self.results:
            d = os.path.join(self.out, "runs", run_name(w, s))
            wf = WeightsFile(os.path.join(d, "model.txt"))
            self.assertEqual((wf.sorting, wf.world, wf.schema), (s, w, "0123456789abcdef"))
            self.assertEqual(len(load_trained(os.path.join(d, "trained.pt")).history), 2)
            self.assertFalse(os.path.exists(os.path.join(d, "checkpoint.pt")))

    def test_second_run_reuses_finished_nets(self):
        again = run_table6(self.source, self.out, ["unum"], ["noisy"], TINY, log=lambda *_: None)
        self.assertEqual(again[("noisy", "unum")]["figures"], self.results[("noisy", "unum")]["figures"])
        changed = TrainConfig(hidden=(8,), max_epochs=1, patience=2, batch=256)
        other = run_table6(self.source, self.out, ["unum"], ["noisy"], changed, log=lambda *_: None)
        self.assertEqual(len(other[("noisy", "unum")]["history"]), 1)
        run_table6(self.source, self.out, ["unum"], ["noisy"], TINY, log=lambda *_: None)  # restore

    def test_missing_truth_is_skipped(self):
        with tempfile.TemporaryDirectory() as out:
            r = run_table6(synthetic.SyntheticSource(rows=600, features=20, with_truth=False), out,
                           ["unum"], ["noisy", "fullstate"], TINY, log=lambda *_: None)
        self.assertEqual(set(r), {("noisy", "unum")})

    def test_markdown_in_the_paper_layout(self):
        path = os.path.join(self.out, "table6.md")
        report.write_markdown(path, self.results, "preface line")
        with open(path) as f:
            text = f.read()
        for title in ("Category", "Unum in Passes", "Index in Passes", "Description", "TargetPosition",
                      "FirstKickAngle", "FirstKickSpeed"):
            self.assertIn(f"| {title} (", text)
        self.assertIn("| Prediction | Type | X_FK | paper | Unum | paper | baseline |", text)
        self.assertIn("*77.23*", text)           # the paper's Category for X_FK beside ours
        self.assertIn("77.37 (Unum_FK)", text)   # the paper's best in the summary
        self.assertIn("FWM inputs", text)
        self.assertIn("most open teammate", text)

    def test_csv_has_ours_paper_baseline_and_fwm_columns(self):
        path = os.path.join(self.out, "table6.csv")
        report.write_csv(path, self.results)
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        self.assertEqual(rows[0][:7], ["prediction", "type", "unit", "X_FK", "X_FK (paper)", "Unum", "Unum (paper)"])
        self.assertEqual(rows[0][-2:], ["FWM X_FK", "FWM Unum"])
        self.assertEqual(len(rows), 10)
        cat = rows[1]
        self.assertEqual(cat[0], "Category")
        self.assertEqual(float(cat[6]), PAPER["category"]["unum"])
        self.assertAlmostEqual(float(cat[5]), self.results[("noisy", "unum")]["figures"]["category"], places=2)

    def test_plots_are_written(self):
        a, b = os.path.join(self.out, "curves.png"), os.path.join(self.out, "conf.png")
        report.plot_learning_curves(a, self.results)
        report.plot_confusion(b, self.results[("noisy", "unum")])
        self.assertGreater(os.path.getsize(a), 1000)
        self.assertGreater(os.path.getsize(b), 1000)

    def test_progress_lines_name_the_net_and_the_time_left(self):
        text = self.log.getvalue()
        self.assertIn("[1/4 wm-unum] epoch 1/2", text)
        self.assertIn("left ~", text)
        self.assertIn("[4/4 fwm-x_fk] test: category=", text)


class ProgressEstimate(unittest.TestCase):
    def test_time_left_from_the_pace_so_far(self):
        now = [0.0]
        out = io.StringIO()
        p = Progress(total=4, max_epochs=10, write=lambda t: out.write(t + "\n"), clock=lambda: now[0])
        p.begin(0, "a")
        self.assertIsNone(p.left())
        # 2 epochs in 20 s: 80 s left for this net, then 3 nets of 100 s.
        self.assertAlmostEqual(p.left(epoch=2, net_seconds=20), 80 + 300)
        now[0] = 100
        p.finish()
        p.begin(1, "b")
        self.assertAlmostEqual(p.left(), 100 + 200)
        p.epoch(5, 10, 25, {"train_loss": 1.0, "val_loss": 1.5, "val_category": 0.5})
        self.assertIn("[2/4 b] epoch 5/10", out.getvalue())
        self.assertIn("left ~", out.getvalue())

    def test_budget_caps_the_estimate(self):
        p = Progress(total=2, max_epochs=100, max_seconds=30, write=lambda t: None, clock=lambda: 0.0)
        p.begin(0, "a")
        self.assertAlmostEqual(p.left(epoch=1, net_seconds=10), 20 + 30)


if __name__ == "__main__":
    unittest.main()


class Budget(unittest.TestCase):
    def test_each_net_gets_a_share_of_what_is_left(self):
        seen = []

        class Source(synthetic.SyntheticSource):
            def load(self, sorting, world):
                now[0] += 10.0                     # every load "takes" 10 s
                return super().load(sorting, world)

        now = [0.0]
        import fullback_train.pipeline as P
        real = P.train_one

        def spy(data, run_dir, config, progress=None, **kw):
            seen.append(config.max_seconds)
            return real(data, run_dir, config, progress, **kw)
        P.train_one = spy
        try:
            with tempfile.TemporaryDirectory() as out:
                run_table6(Source(rows=600, features=24), out, ["unum", "x"], ["noisy"],
                           TrainConfig(hidden=(4,), max_epochs=1), log=lambda *_: None,
                           budget_seconds=100.0, clock=lambda: now[0])
        finally:
            P.train_one = real
        self.assertEqual(seen, [100.0 / 2, 90.0 / 1])   # the loads are part of the budget


class ReuseUnread(unittest.TestCase):
    def test_a_finished_run_is_reused_without_loading_its_data(self):
        loads = []

        class Counting(synthetic.SyntheticSource):
            def load(self, sorting, world):
                loads.append((sorting, world))
                return super().load(sorting, world)

        src = Counting(rows=600, features=24)
        with tempfile.TemporaryDirectory() as out:
            first = run_table6(src, out, ["unum"], ["noisy"], TINY, log=lambda *_: None)
            self.assertEqual(loads, [("unum", "noisy")])
            again = run_table6(src, out, ["unum"], ["noisy"], TINY, log=lambda *_: None)
            self.assertEqual(loads, [("unum", "noisy")])
            self.assertEqual(again, first)
