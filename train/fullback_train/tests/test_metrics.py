import unittest

import numpy as np

from fullback_train import heads as H, metrics, synthetic


class AngleError(unittest.TestCase):
    def test_wraps_around(self):
        np.testing.assert_allclose(metrics.angle_error_deg([359, 1, -170, 90], [1, 359, 170, -90]), [2, 2, 20, 180])

    def test_is_symmetric_and_never_above_180(self):
        a = np.random.default_rng(0).uniform(-720, 720, 1000)
        b = np.random.default_rng(1).uniform(-720, 720, 1000)
        e = metrics.angle_error_deg(a, b)
        np.testing.assert_allclose(e, metrics.angle_error_deg(b, a))
        self.assertTrue((e >= 0).all() and (e <= 180).all())


class Figures(unittest.TestCase):
    def setUp(self):
        self.data = synthetic.make(rows=500)
        self.heads = H.make_heads(self.data)
        self.targets = H.head_targets(self.data, self.heads)

    def perfect(self):
        t = self.targets
        return {"category": t["category"][0], "target_unum": t["target_unum"][0],
                "target_index": t["target_index"][0], "description": t["description"][0],
                "pass_unum": t["target_unum"][0], "pass_index": t["target_index"][0],
                "target_pos": t["target_pos"][0], "first_kick_angle": t["first_kick_angle"][0] * 3.0,
                "first_kick_speed": t["first_kick_speed"][0]}

    def test_perfect_predictions(self):
        f = metrics.figures(self.perfect(), self.targets, self.data)
        for k in ("category", "unum", "unum_in_passes", "index", "index_in_passes", "description"):
            self.assertEqual(f[k], 100.0, k)
        for k in ("target_position", "first_kick_angle", "first_kick_speed"):
            self.assertAlmostEqual(f[k], 0.0, places=3, msg=k)

    def test_errors_in_their_units(self):
        p = self.perfect()
        p["target_pos"] = p["target_pos"] + np.array([3.0, 4.0], np.float32)
        a = np.radians(self.data.labels["first_kick_angle"] + 10.0)
        p["first_kick_angle"] = np.stack([np.cos(a), np.sin(a)], 1)
        p["first_kick_speed"] = p["first_kick_speed"] - 0.25
        p["category"] = (p["category"] + 1) % 4
        f = metrics.figures(p, self.targets, self.data)
        self.assertAlmostEqual(f["target_position"], 5.0, places=4)
        self.assertAlmostEqual(f["first_kick_angle"], 10.0, places=3)
        self.assertAlmostEqual(f["first_kick_speed"], 0.25, places=5)
        self.assertEqual(f["category"], 0.0)

    def test_in_passes_counts_only_pass_rows(self):
        p = self.perfect()
        wrong = ~self.data.is_pass
        p["target_unum"] = np.where(wrong, (p["target_unum"] + 1) % 11, p["target_unum"])
        p["pass_unum"] = np.where(wrong, (p["pass_unum"] + 1) % 11, p["pass_unum"])
        f = metrics.figures(p, self.targets, self.data)
        self.assertEqual(f["unum_in_passes"], 100.0)
        self.assertAlmostEqual(f["unum"], 100.0 * self.data.is_pass.mean(), places=6)

    def test_in_passes_is_scored_on_the_receiver_head(self):
        p = self.perfect()
        p["pass_unum"] = (p["pass_unum"] + 1) % 11      # the receiver head wrong everywhere
        f = metrics.figures(p, self.targets, self.data)
        self.assertEqual(f["unum_in_passes"], 0.0)
        self.assertEqual(f["unum"], 100.0)

    def test_receiver_heads_learn_from_pass_rows_only(self):
        for name in ("pass_unum", "pass_index"):
            _, m = self.targets[name]
            self.assertTrue(m.any())
            self.assertFalse((m & ~self.data.is_pass).any(), name)

    def test_kick_angle_leaves_out_holds(self):
        _, m = self.targets["first_kick_angle"]
        self.assertFalse((m & self.data.is_hold).any())
        self.assertTrue((m | self.data.is_hold).all())


class Baselines(unittest.TestCase):
    def test_majority_and_hints(self):
        d = synthetic.make(rows=2000)
        tr, te = d.subset(np.arange(1000)), d.subset(np.arange(1000, 2000))
        b = metrics.baselines(tr, te)
        maj = np.bincount(tr.labels["category"]).argmax()
        self.assertAlmostEqual(b["category"]["majority"], 100 * np.mean(te.labels["category"] == maj))
        # The synthetic target is the most open teammate: that baseline is perfect.
        self.assertEqual(b["unum"]["most open teammate"], 100.0)
        self.assertIn("holder's body direction", b["first_kick_angle"])
        self.assertEqual(metrics.best_baseline("unum", b["unum"]), ("most open teammate", 100.0))
        name, v = metrics.best_baseline("first_kick_angle", b["first_kick_angle"])
        self.assertEqual(v, min(b["first_kick_angle"].values()))

    def test_no_hint_no_baseline(self):
        d = synthetic.make(rows=600)
        d.hints.clear()
        b = metrics.baselines(d, d)
        self.assertEqual(set(b["unum"]), {"majority"})
        self.assertNotIn("holder's body direction", b["first_kick_angle"])


if __name__ == "__main__":
    unittest.main()
