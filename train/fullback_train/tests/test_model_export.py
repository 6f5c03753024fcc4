import os
import tempfile
import unittest

import numpy as np
import torch

from fullback_train import export, heads as H, metrics, synthetic
from fullback_train.model import TrainConfig, fit
from fullback_train.split import split_by_match

QUICK = TrainConfig(hidden=(24, 16), max_epochs=12, patience=3, batch=64, lr=5e-3, seed=3)


class Interrupt(Exception):
    pass


def parts(data):
    tr, va, te = split_by_match(data.match)
    return data.subset(tr), data.subset(va), data.subset(te)


class Training(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        torch.set_num_threads(1)
        cls.data = synthetic.make(rows=3000, noise=0.1)
        cls.train, cls.val, cls.test = parts(cls.data)
        cls.heads = H.make_heads(cls.data)
        cls.trained = fit(cls.train, cls.val, cls.heads, QUICK)

    def test_learns_beyond_the_baselines(self):
        f = metrics.evaluate(self.trained, self.test)
        b = metrics.baselines(self.train, self.test)
        self.assertGreater(f["category"], b["category"]["majority"] + 15)
        self.assertGreater(f["unum"], b["unum"]["majority"] + 15)
        self.assertLess(f["target_position"], b["target_position"]["training mean"] * 0.6)
        self.assertLess(f["first_kick_speed"], b["first_kick_speed"]["training median"])

    def test_constant_column_is_dropped(self):
        self.assertFalse(self.trained.inputs.used[-1])
        self.assertEqual(self.trained.net[0].in_features, self.data.features.shape[1] - 1)

    def test_history_has_one_record_per_epoch(self):
        self.assertEqual([h["epoch"] for h in self.trained.history], list(range(1, len(self.trained.history) + 1)))
        self.assertIn("val_category", self.trained.history[0])

    def test_resume_after_interruption_gives_the_same_net(self):
        with tempfile.TemporaryDirectory() as tmp:
            ckpt = os.path.join(tmp, "c.pt")

            def stop_after_two(epoch, *_):
                if epoch == 2:
                    raise Interrupt()
            with self.assertRaises(Interrupt):
                fit(self.train, self.val, self.heads, QUICK, checkpoint=ckpt, progress=stop_after_two)
            self.assertTrue(os.path.exists(ckpt))
            epochs = []
            resumed = fit(self.train, self.val, self.heads, QUICK, checkpoint=ckpt,
                          progress=lambda e, *_: epochs.append(e))
        self.assertEqual(epochs[0], 3)       # continued, not restarted
        self.assertEqual(len(resumed.history), len(self.trained.history))
        for a, b in zip(resumed.net.state_dict().values(), self.trained.net.state_dict().values()):
            torch.testing.assert_close(a, b)

    def test_changed_config_does_not_resume(self):
        with tempfile.TemporaryDirectory() as tmp:
            ckpt = os.path.join(tmp, "c.pt")
            fit(self.train, self.val, self.heads, TrainConfig(hidden=(8,), max_epochs=1), checkpoint=ckpt)
            epochs = []
            fit(self.train, self.val, self.heads, TrainConfig(hidden=(8,), max_epochs=2, seed=9), checkpoint=ckpt,
                progress=lambda e, *_: epochs.append(e))
        self.assertEqual(epochs, [1, 2])

    def test_time_budget_stops_training(self):
        t = fit(self.train, self.val, self.heads, TrainConfig(hidden=(8,), max_epochs=50, patience=50, max_seconds=1e-9))
        self.assertEqual(len(t.history), 1)
        self.assertEqual(t.stopped, "time_budget")

    def test_exported_file_computes_what_torch_computes(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "m.txt")
            export.write(path, self.trained, "0123456789abcdef", "unum_fk", "noisy", comment="test\nnet")
            w = export.WeightsFile(path)
        self.assertEqual((w.schema, w.sorting, w.world), ("0123456789abcdef", "unum_fk", "noisy"))
        self.assertEqual(len(w.shift), self.data.features.shape[1])
        self.assertEqual(w.layers[0][1].shape, (24, self.data.features.shape[1]))
        self.assertTrue((w.layers[0][1][:, -1] == 0).all())       # the constant column
        self.assertEqual([o[0] for o in w.outputs], [h.name for h in self.heads])
        self.assertEqual({o[0]: o[4] for o in w.outputs}["first_kick_angle"], ["cos", "sin"])
        x = self.test.features[:200]
        got = w.evaluate(x)
        raw = self.trained.outputs(x).astype(np.float64)
        pred = self.trained.predict(x)
        for h in self.heads:
            if h.kind == "class":
                s = raw[:, h.offset:h.offset + h.size]
                e = np.exp(s - s.max(1, keepdims=True))
                np.testing.assert_allclose(got[h.name], e / e.sum(1, keepdims=True), atol=1e-5)
            else:
                np.testing.assert_allclose(got[h.name], pred[h.name], atol=1e-4, rtol=1e-5)
        # Raw units: the speed head predicts about 1.5 m/cycle, not a standardised 0.
        self.assertAlmostEqual(float(np.mean(got["first_kick_speed"])), 1.5, delta=0.3)

    def test_exporter_rejects_a_bad_hash_or_world(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "m.txt")
            with self.assertRaises(ValueError):
                export.write(path, self.trained, "XYZ", "unum", "noisy")
            with self.assertRaises(ValueError):
                export.write(path, self.trained, "none", "unum", "truth")
            export.write(path, self.trained, "", "unum", "fullstate")
            self.assertEqual(export.WeightsFile(path).schema, "none")

    def test_reader_rejects_anything_after_end(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "m.txt")
            export.write(path, self.trained, "none", "unum", "noisy")
            with open(path, "a") as f:
                f.write("# a comment is fine\n")
            export.WeightsFile(path)
            with open(path, "a") as f:
                f.write("1.0\n")
            with self.assertRaises(ValueError):
                export.WeightsFile(path)


if __name__ == "__main__":
    unittest.main()
