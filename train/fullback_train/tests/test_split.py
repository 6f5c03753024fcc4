import unittest

import numpy as np

from fullback_train.split import split_by_match


class SplitByMatch(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(1)
        self.match = rng.integers(0, 40, 5000)

    def test_no_match_on_two_sides_and_every_row_once(self):
        tr, va, te = split_by_match(self.match)
        sets = [set(self.match[s].tolist()) for s in (tr, va, te)]
        self.assertFalse(sets[0] & sets[1] or sets[0] & sets[2] or sets[1] & sets[2])
        self.assertEqual(sorted(np.concatenate([tr, va, te]).tolist()), list(range(len(self.match))))

    def test_shares_are_near_the_fractions(self):
        tr, va, te = split_by_match(self.match, (0.8, 0.1, 0.1))
        self.assertGreater(len(tr) / len(self.match), 0.7)
        self.assertLess(abs(len(te) / len(self.match) - 0.1), 0.05)

    def test_fixed_seed_repeats_and_another_seed_differs(self):
        a = split_by_match(self.match, seed=5)
        b = split_by_match(self.match, seed=5)
        c = split_by_match(self.match, seed=6)
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x, y)
        self.assertFalse(all(len(x) == len(y) and (x == y).all() for x, y in zip(a, c)))

    def test_row_order_does_not_matter(self):
        perm = np.random.default_rng(3).permutation(len(self.match))
        a = split_by_match(self.match)
        b = split_by_match(self.match[perm])
        self.assertEqual(set(self.match[a[2]].tolist()), set(self.match[perm][b[2]].tolist()))

    def test_three_matches_give_one_each(self):
        tr, va, te = split_by_match(np.array([7, 7, 8, 9, 9, 9]))
        self.assertTrue(len(tr) and len(va) and len(te))

    def test_too_few_matches_is_an_error(self):
        with self.assertRaises(ValueError):
            split_by_match(np.array([1, 1, 2]))
        with self.assertRaises(ValueError):
            split_by_match(self.match, (0.5, 0.5, 0.5))


if __name__ == "__main__":
    unittest.main()
