#!/usr/bin/python3
"""Writes default-433.toml: the default team's 4-3-3 as ball-position samples.

Each line's homes come from one rule per line of the team (x follows the ball at a rate and is
clamped to a band; y keeps the line's shape, squeezed towards the ball's side), sampled on a
grid of ball positions; the formation plugin interpolates between samples (Delaunay).
Run: python3 config/formations/make_default_433.py > config/formations/default-433.toml
"""

GRID_X = [-52.5, -40, -28, -16, -4, 8, 20, 32, 44, 52.5]
GRID_Y = [-34, -20, -8, 0, 8, 20, 34]
BASE_Y = {2: -20, 3: -7, 4: 7, 5: 20, 6: -14, 7: 0, 8: 14, 9: -19, 10: 0, 11: 19}

# line: (x at ball x = 0, rate per metre of ball x, min x, max x, y squeeze, y follow)
LINES = {
    "back": (-17.0, 0.55, -43.0, 2.0, 0.80, 0.30),
    "mid": (-4.0, 0.65, -34.0, 27.0, 0.85, 0.35),
    "front": (9.0, 0.60, -12.0, 40.0, 1.00, 0.25),
}
LINE_OF = {2: "back", 3: "back", 4: "back", 5: "back", 6: "mid", 7: "mid", 8: "mid", 9: "front", 10: "front", 11: "front"}


def clamp(v, lo, hi):
    return max(lo, min(hi, v))


def homes(bx, by, shift=0.0):
    out = {1: (-49.0, clamp(by * 0.1, -2.5, 2.5))}
    for u in range(2, 12):
        x0, rate, lo, hi, squeeze, follow = LINES[LINE_OF[u]]
        x = clamp(x0 + rate * bx + shift, lo, hi)
        y = clamp(BASE_Y[u] * squeeze + follow * by, -32.0, 32.0)
        out[u] = (x, y)
    # Deep defence: the back four stays goal-side of the ball.
    if bx < -30:
        for u in (2, 3, 4, 5):
            x, y = out[u]
            out[u] = (min(x, bx - 2.0) if bx - 2.0 > -47 else -47.0, y)
    # In the attacking third the front three go for the box: centre forward near the penalty spot.
    if bx > 30:
        for u, ty in ((9, -9.0), (10, 0.0), (11, 9.0)):
            x, y = out[u]
            w = min(1.0, (bx - 30.0) / 15.0)
            out[u] = (x, y * (1 - w) + (ty + 0.3 * by) * w)
    return out


def fmt(v):
    s = "%.1f" % v
    return s[:-2] if s.endswith(".0") else s


def line(name, n, bx, by, h):
    vals = [bx, by] + [c for u in range(1, 12) for c in h[u]]
    return "%s_%d = [%s]" % (name, n, ", ".join(fmt(v) for v in vals))


def grid(name, shift):
    n = 0
    for bx in GRID_X:
        for by in GRID_Y:
            n += 1
            print(line(name, n, bx, by, homes(bx, by, shift)))


print("""# Fullback default formation 4-3-3 (plugins/move 'formation'), written by make_default_433.py.
# Each sample: <situation>_<n> = [ball_x, ball_y,  x1, y1,  x2, y2, ...,  x11, y11]  (own-team frame,
# we attack towards +x). Homes for other ball positions are interpolated inside the Delaunay
# triangulation of the samples' ball positions (nearest sample outside it). Situations without
# samples fall back: our_/their_ kick_in, corner_kick, goal_kick, free_kick, goalie_free_kick ->
# our_/their_set_play -> play_on; before_kick_off -> their_kick_off -> play_on.
# Players: 1 goalie, 2-5 back four (L to R), 6-8 midfield three, 9-11 front three.
# Lines follow the ball: back four x = -17 + 0.55 bx in [-43, 2], midfield -4 + 0.65 bx in
# [-34, 27], front three 9 + 0.6 bx in [-12, 40] (the plugin keeps them onside); y keeps the
# shape, squeezed and shifted towards the ball's side. Grid: the whole pitch, ball x in {-52.5 .. 52.5},
# y in {-34 .. 34}. Corner kicks and their goal kicks / goalie free kicks have their own samples.
""")
print("# ---- play on")
grid("play_on", 0.0)
print("\n# ---- our set plays: a little more forward")
grid("our_set_play", 3.0)
print("\n# ---- their set plays: a little deeper")
grid("their_set_play", -3.0)
print("\n# ---- corner kicks: ours crowd their box, theirs defend ours (forwards wait for the counter)")
for n, sy in enumerate((-1, 1), 1):
    bx, by = 52.5, 34.0 * sy
    h = homes(46, by)
    # near post, centre, far post; the midfield three at the edge of the box
    h.update({9: (46.0, 5.0 * sy), 10: (47.5, 0.0), 11: (44.0, -7.0 * sy),
              6: (36.0, -10.0), 7: (38.0, 3.0 * sy), 8: (36.0, 10.0)})
    print(line("our_corner_kick", n, bx, by, h))
for n, sy in enumerate((-1, 1), 1):
    bx, by = -52.5, 34.0 * sy
    h = homes(-50, by)
    h.update({2: (-48.0, -8.0), 3: (-49.0, -2.5), 4: (-49.0, 2.5), 5: (-48.0, 8.0),
              6: (-44.0, -9.0 * sy * -1), 7: (-45.0, 0.0), 8: (-40.0, 10.0 * sy),
              9: (-30.0, -15.0), 10: (-22.0, 0.0), 11: (-30.0, 15.0)})
    print(line("their_corner_kick", n, bx, by, h))
print("\n# ---- their goal kick and goalie free kick: wait outside their penalty area")
for n, by in enumerate((-9, 9), 1):
    h = homes(35, 0)
    for u, y in ((9, -14.0), (10, 0.0), (11, 14.0)):
        h[u] = (min(h[u][0], 34.5), y)
    print(line("their_goal_kick", n, 47, by, h))
for n, by in enumerate((-12, 0, 12), 1):
    h = homes(30, by * 0.5)
    for u in (9, 10, 11):
        h[u] = (min(h[u][0], 34.5), h[u][1])
    print(line("their_goalie_free_kick", n, 44, by, h))
print("\n# ---- kick-offs (one sample each: the ball is at the centre; the plugin keeps everyone in our half)")
ko = homes(0, 0)
ko_our = dict(ko)
ko_our[10] = (-0.3, 0.0)
ko_our[9] = (-1.0, -12.0)
ko_our[11] = (-1.0, 12.0)
print(line("our_kick_off", 1, 0, 0, ko_our))
ko_their = {u: (min(x, -10.5 if u >= 9 else x), y) for u, (x, y) in ko.items()}
ko_their = {u: (min(x, -1.0), y) for u, (x, y) in ko_their.items()}
for u, (x, y) in ko_their.items():  # outside the centre circle (9.15 m) with a margin
    if x * x + y * y < 9.8 ** 2:
        ko_their[u] = (-((9.8 ** 2 - y * y) ** 0.5), y)
print(line("their_kick_off", 1, 0, 0, ko_their))
print("\n# ---- our goal kick and goalie free kick: spread wide to receive")
for n, by in enumerate((-9, 9), 1):
    h = homes(-30, 0)
    for u in (2, 5):
        h[u] = (-40.0, 26.0 if u == 5 else -26.0)
    print(line("our_goal_kick", n, -47, by, h))
for n, by in enumerate((-12, 0, 12), 1):
    h = homes(-25, by * 0.5)
    h[1] = (-44.0, by)
    for u in (2, 5):
        h[u] = (-36.0, 26.0 if u == 5 else -26.0)
    print(line("our_goalie_free_kick", n, -44, by, h))
