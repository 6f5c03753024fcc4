#!/usr/bin/env python3
"""Rule faults of a team, read from the play modes of game logs (.rcg): free_kick_fault (the taker
of a restart touched the ball again after a dash; split by the restart before it), back_pass (our
goalie caught a ball a teammate played), foul_charge (a tackle called a foul) and offside, per
team, in total and per match. Each of them gives the other team a free kick, often near our goal.

  tools/restart_faults.py --team NAME MATCH.rcg...
"""
import argparse
import re
import sys
from collections import Counter

TEAM = re.compile(r'^\(team \d+ (\S+) (\S+)')
PLAYMODE = re.compile(r'^\(playmode (\d+) (\S+)\)')
KINDS = ('free_kick_fault', 'back_pass', 'foul_charge', 'offside')


def faults(path, team):
    """Counter of (kind, 'us' | 'them', restart before it or '') in one log; False when the team is not in it."""
    out, side, prev = Counter(), None, 'before_kick_off'
    with open(path, errors='replace') as f:
        for line in f:
            m = TEAM.match(line)
            if m and side is None:
                side = 'l' if m.group(1) == team else 'r' if m.group(2) == team else None
                if side is None:
                    return False
                continue
            m = PLAYMODE.match(line)
            if not m:
                continue
            mode = m.group(2)
            for kind in KINDS:
                if mode.startswith(kind + '_'):
                    who = 'us' if mode.endswith('_' + side) else 'them'
                    out[(kind, who, prev if kind == 'free_kick_fault' else '')] += 1
            prev = mode
    return out if side else False


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--team', required=True)
    ap.add_argument('logs', nargs='+')
    a = ap.parse_args(argv)
    total, n = Counter(), 0
    for p in a.logs:
        c = faults(p, a.team)
        if c is False:
            print(f'{p}: no team {a.team}', file=sys.stderr)
            return 2
        total.update(c)
        n += 1
    print(f'{n} matches, {a.team}')
    for (kind, who, before), k in sorted(total.items()):
        label = kind + (f' after {before}' if before else '')
        print(f'  {who:4} {label:38} {k:4}  {k / n:.2f} a match')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
