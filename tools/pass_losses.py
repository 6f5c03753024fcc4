#!/usr/bin/env python3
"""Why our passes are cut out: each pass of the team under test that an opponent touched next,
read from a game log (.rcg, ULG5/6) beside the team's chain trace (FULLBACK_CHAIN_TRACE=1 in the
team's environment; fullback-match keeps its stderr in team_l.log). For each, the interceptor's
true place when the pass was decided against what the holder's world model had there:

  unknown    no opponent of the holder's scene within --near m of the interceptor
  stale      the nearest one was last seen --stale cycles ago or more
  known      seen lately: the reach model (or the kick) misjudged it
  contest    one of theirs kicked the ball in the same cycle as the pass (and won it)

and the kick's error: the ball's real direction against the planned target's.

  tools/pass_losses.py MATCH.rcg TEAM.log --team NAME [--near 4] [--stale 3] [--list]
"""
import argparse
import math
import re
import sys
from collections import Counter

SHOW = re.compile(r'^\(show (\d+) ')
BALL = re.compile(r'\(\(b\) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+)\)')
PLAYER = re.compile(r'\(\((l|r) (\d+)\) \d+ (0x[0-9a-f]+) ([-\d.e]+) ([-\d.e]+)[^(]*(?:\([^c][^)]*\) )*\(c (\d+)')
TEAM = re.compile(r'^\(team \d+ (\S+) (\S+)')
PLAYMODE = re.compile(r'^\(playmode (\d+) (\S+)\)')
CHAIN = re.compile(r'CHAIN t=(\d+) u=(\d+) .*?desc=(.*?) tgt=([-\d.]+),([-\d.]+) spd=([-\d.]+).*?path=(.*?)(?: opps=(\S*))?$')


def read_rcg(path):
    """cycle -> (ball (x, y), {(side, unum): (x, y, kicks)}, playmode); team names."""
    shows, names, mode = {}, None, 'before_kick_off'
    with open(path, errors='replace') as f:
        for line in f:
            m = PLAYMODE.match(line)
            if m:
                mode = m.group(2)
                continue
            m = TEAM.match(line)
            if m:
                names = (m.group(1), m.group(2))
                continue
            m = SHOW.match(line)
            if not m:
                continue
            b = BALL.search(line)
            players = {(p.group(1), int(p.group(2))): (float(p.group(4)), float(p.group(5)), int(p.group(6)))
                       for p in PLAYER.finditer(line)}
            shows[int(m.group(1))] = ((float(b.group(1)), float(b.group(2))), players, mode)
    return shows, names


def read_trace(path):
    """(cycle, unum) -> (desc, target, opps [(x, y, count)])."""
    out = {}
    with open(path, errors='replace') as f:
        for line in f:
            m = CHAIN.search(line)
            if not m:
                continue
            opps = []
            if m.group(8):
                for o in m.group(8).split(';'):
                    x, y, c = o.split(',')
                    opps.append((float(x), float(y), int(c)))
            out[(int(m.group(1)), int(m.group(2)))] = (m.group(3), (float(m.group(4)), float(m.group(5))), opps)
    return out


def touches(shows):
    """Kicks in play on, in order: (cycle the kick took effect, side, unum)."""
    seq, prev = [], {}
    for cyc in sorted(shows):
        _, players, mode = shows[cyc]
        for key, (_, _, kicks) in players.items():
            if key in prev and kicks > prev[key] and mode == 'play_on':
                seq.append((cyc, key[0], key[1]))
            prev[key] = kicks
    return seq


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('rcg')
    ap.add_argument('trace')
    ap.add_argument('--team', required=True, help='our team name in the log')
    ap.add_argument('--near', type=float, default=4.0)
    ap.add_argument('--stale', type=int, default=3)
    ap.add_argument('--list', action='store_true', help='one line per lost pass')
    a = ap.parse_args()
    shows, names = read_rcg(a.rcg)
    if not names or a.team not in names:
        sys.exit(f'pass_losses: team {a.team!r} not in {a.rcg} (teams {names})')
    side = 'l' if names[0] == a.team else 'r'
    flip = -1.0 if side == 'r' else 1.0  # the trace is in our frame: we attack +x
    trace = read_trace(a.trace)
    seq = touches(shows)
    kinds, errors = Counter(), []
    passes = 0
    for i, (cyc, s, u) in enumerate(seq[:-1]):
        if s != side:
            continue
        # The decision of the kick that took effect at cyc was made at cyc - 1.
        dec = trace.get((cyc - 1, u))
        if not dec or 'pass' not in dec[0] and dec[0] != 'cross':
            continue
        passes += 1
        # Who has it next: the first later cycle in which one side alone kicks (a same-cycle
        # kick by both is a contest, decided by the touch after it).
        contested = any(c == cyc and t != side for c, t, _ in seq[i + 1:i + 12])
        nxt = None
        for j in range(i + 1, len(seq)):
            c = seq[j][0]
            if c == cyc:
                continue
            sides = {t for cc, t, _ in seq[j:j + 23] if cc == c}
            if len(sides) == 1:
                nxt = seq[j]
                break
        if nxt is None or nxt[1] == side:
            continue
        desc, tgt, opps = dec
        ball_then = shows[cyc - 1][0]
        ix, iy, _ = shows[cyc - 1][1][(nxt[1], nxt[2])]
        true = (flip * ix, flip * iy)
        near = min(opps, key=lambda o: math.dist(o[:2], true), default=None)
        d = math.dist(near[:2], true) if near else 1e9
        kind = 'unknown' if d > a.near else ('stale' if near[2] >= a.stale else 'known')
        if contested:
            kind = 'contest'  # their player kicked it in the same cycle
        kinds[kind] += 1
        # Kick error: the ball's direction over the next cycle against the target's.
        b0, b1 = shows[cyc - 1][0], shows.get(cyc + 1, shows[cyc])[0]
        real = math.degrees(math.atan2(flip * (b1[1] - b0[1]), flip * (b1[0] - b0[0])))
        want = math.degrees(math.atan2(tgt[1] - flip * b0[1], tgt[0] - flip * b0[0]))
        err = (real - want + 180.0) % 360.0 - 180.0
        errors.append(abs(err))
        if a.list:
            print(f'{cyc - 1:5d} {u:2d} {desc:13s} to ({tgt[0]:6.1f},{tgt[1]:6.1f}) cut by {nxt[2]:2d} at '
                  f'({true[0]:6.1f},{true[1]:6.1f}) after {nxt[0] - cyc:2d} cycles; scene: {kind}'
                  f' (nearest {d:4.1f} m, seen {near[2] if near else -1} ago); kick off by {err:+5.1f} deg')
    lost = sum(kinds.values())
    print(f'{a.team} ({side}): {passes} passes decided, {lost} cut out')
    for k in ('contest', 'unknown', 'stale', 'known'):
        print(f'  {k:8s} {kinds[k]:3d}  ({100.0 * kinds[k] / max(lost, 1):.0f}%)')
    if errors:
        errors.sort()
        print(f'  kick direction error of the lost passes: median {errors[len(errors) // 2]:.1f} deg, '
              f'max {errors[-1]:.1f} deg')


if __name__ == '__main__':
    main()
