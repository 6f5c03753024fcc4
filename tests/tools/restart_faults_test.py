"""tools/restart_faults.py on a hand-made play-mode sequence: whose faults, and the restart before
a free_kick_fault."""
import os
import subprocess
import sys
import tempfile
import unittest

TOOL = os.path.join(os.environ.get('FULLBACK_TOOLS', os.path.join(os.path.dirname(__file__), '..', '..', 'tools')),
                    'restart_faults.py')

MODES = ['goal_kick_l', 'free_kick_fault_l', 'free_kick_r', 'play_on', 'back_pass_r', 'indirect_free_kick_l',
         'play_on', 'foul_charge_r', 'free_kick_l', 'play_on', 'free_kick_fault_l']


def rcg(left, right):
    lines = ['ULG6', f'(team 1 {left} {right} 0 0)']
    lines += [f'(playmode {i * 10} {m})' for i, m in enumerate(MODES)]
    return '\n'.join(lines) + '\n'


def run(*args):
    return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)


class RestartFaults(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.log = os.path.join(self.dir.name, 'm.rcg')
        with open(self.log, 'w') as f:
            f.write(rcg('Ours', 'Theirs'))

    def tearDown(self):
        self.dir.cleanup()

    def test_counts_by_side_and_restart(self):
        r = run('--team', 'Ours', self.log, self.log)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn('2 matches, Ours', r.stdout)
        self.assertRegex(r.stdout, r'(?m)^  us   free_kick_fault after goal_kick_l\s+2  1\.00 a match')
        self.assertRegex(r.stdout, r'(?m)^  us   free_kick_fault after play_on\s+2  1\.00 a match')
        self.assertRegex(r.stdout, r'(?m)^  them back_pass\s+2')
        self.assertRegex(r.stdout, r'(?m)^  them foul_charge\s+2')

    def test_the_other_team_sees_them_as_theirs(self):
        r = run('--team', 'Theirs', self.log)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r'(?m)^  them free_kick_fault after goal_kick_l\s+1')
        self.assertRegex(r.stdout, r'(?m)^  us   back_pass\s+1')

    def test_a_team_not_in_the_log_is_an_error(self):
        r = run('--team', 'Nobody', self.log)
        self.assertEqual(r.returncode, 2)
        self.assertIn('no team Nobody', r.stderr)


if __name__ == '__main__':
    unittest.main()
