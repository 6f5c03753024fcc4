import contextlib
import io
import os
import tempfile
import unittest

import torch

from fullback_train import cli, check, synthetic
from fullback_train.export import WeightsFile


class QuickRun(unittest.TestCase):
    """The whole command on synthetic data: every sorting, reports, plots, importance, the
    best net and its card; then what CI checks after train.sh --quick."""

    def test_quick_run_writes_everything_check_wants(self):
        torch.set_num_threads(1)
        with tempfile.TemporaryDirectory() as out:
            err = io.StringIO()
            with contextlib.redirect_stderr(err):
                rc = cli.main(["unused", out, "--quick", "--worlds", "noisy"],
                              source=synthetic.SyntheticSource(rows=1500, matches=10, features=32))
            self.assertEqual(rc, 0)
            self.assertEqual(check.problems(out, ["noisy"]), [])
            self.assertTrue(check.problems(out, ["noisy", "fullstate"]))     # no FWM runs: check says so
            best = [f for f in os.listdir(out) if f.startswith("behaviour_") and f.endswith(".txt")]
            self.assertEqual(len(best), 1)
            self.assertEqual(WeightsFile(os.path.join(out, best[0])).world, "noisy")
            with open(os.path.join(out, best[0][:-4] + ".md")) as f:
                card = f.read()
            self.assertIn("schema hash: 0123456789abcdef", card)
            self.assertIn("[10/10 wm-afc_fk]", err.getvalue())
            os.remove(os.path.join(out, "importance.png"))
            self.assertIn(f"{out}/importance.png missing", check.problems(out, ["noisy"]))


if __name__ == "__main__":
    unittest.main()
