"""tools/pass_losses.py on a hand-made game log and chain trace: our player 1 passes at cycle 1,
their player 2 touches the ball next, at cycle 6; what the holder's scene had decides the label."""
import os
import subprocess
import sys
import tempfile
import unittest

TOOL = os.path.join(os.environ.get('FULLBACK_TOOLS', os.path.join(os.path.dirname(__file__), '..', '..', 'tools')),
                    'pass_losses.py')


def player(side, unum, x, y, kicks):
    return (f'(({side} {unum}) 0 0x1 {x} {y} 0 0 0 0 (v h 90) (s 8000 1 1 130600) '
            f'(c {kicks} 0 0 0 0 0 0 0 0 0 0 0))')


def rcg(left, right, ours_side):
    """Cycles 0..8: our 1 kicks at 2 (decided at 1), their 2 at 6 standing at (10, 5) in our frame."""
    sign = 1 if ours_side == 'l' else -1
    lines = ['ULG6', f'(team 1 {left} {right} 0 0)', '(playmode 1 play_on)']
    for t in range(9):
        ours = player(ours_side, 1, sign * -0.6, 0, 1 if t >= 2 else 0)
        theirs = player('r' if ours_side == 'l' else 'l', 2, sign * 10, sign * 5, 1 if t >= 6 else 0)
        bx = sign * min(t, 6) * 1.5
        lines.append(f'(show {t} ((b) {bx} 0 0 0) {ours} {theirs})')
    return '\n'.join(lines) + '\n'


def write(path, text):
    with open(path, 'w') as f:
        f.write(text)


def count(kind, n):
    """The summary line of one kind: '  known      1  (100%)'."""
    return rf'(?m)^  {kind}\s+{n}\b'


def trace(opps):
    return ('CHAIN t=1 u=1 ball=0.0,0.0 cat=3 desc=direct pass tgt=10.0,0.0 spd=2.00 val=1.0 len=1 '
            f'shot=0.00 nodes=10 path=direct pass(0.90) opps={opps}\n')


class PassLosses(unittest.TestCase):
    def run_tool(self, log, team_log):
        with tempfile.TemporaryDirectory() as d:
            r, t = os.path.join(d, 'm.rcg'), os.path.join(d, 'team.log')
            write(r, log)
            write(t, team_log)
            out = subprocess.run([sys.executable, TOOL, r, t, '--team', 'FB', '--list'], capture_output=True, text=True)
            self.assertEqual(out.returncode, 0, out.stderr)
            return out.stdout

    def test_interceptor_missing_from_the_scene_is_unknown(self):
        out = self.run_tool(rcg('FB', 'HB', 'l'), trace('30.0,30.0,0'))
        self.assertIn('1 passes decided, 1 cut out', out)
        self.assertRegex(out, count('unknown', 1))

    def test_seen_lately_is_known_and_seen_long_ago_is_stale(self):
        self.assertRegex(self.run_tool(rcg('FB', 'HB', 'l'), trace('10.0,5.5,1')), count('known', 1))
        self.assertRegex(self.run_tool(rcg('FB', 'HB', 'l'), trace('10.0,5.5,7')), count('stale', 1))

    def test_on_the_right_the_log_is_read_in_our_frame(self):
        out = self.run_tool(rcg('HB', 'FB', 'r'), trace('10.0,5.5,1'))
        self.assertIn('FB (r): 1 passes decided, 1 cut out', out)
        self.assertRegex(out, count('known', 1))

    def test_a_team_not_in_the_log_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            r, t = os.path.join(d, 'm.rcg'), os.path.join(d, 'team.log')
            write(r, rcg('A', 'B', 'l'))
            write(t, trace(''))
            out = subprocess.run([sys.executable, TOOL, r, t, '--team', 'FB'], capture_output=True, text=True)
            self.assertNotEqual(out.returncode, 0)
            self.assertIn("team 'FB' not in", out.stderr)


if __name__ == '__main__':
    unittest.main()
