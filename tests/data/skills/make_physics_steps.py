#!/usr/bin/python3
"""Trims rcssserver 19 physics recordings (JSON Lines, one object per step; see the fixtures
README of the project's shared data) into physics_steps.tsv for tests/skills: one line per single
kick/dash/turn of player l1 with the state it acted on and the recorded state one step later.

usage: make_physics_steps.py <physics fixtures dir> > physics_steps.tsv
"""
import json
import re
import sys

FILES = ["kick.jsonl", "dash_power100.jsonl", "dash_power50.jsonl", "dash_dir45.jsonl",
         "dash_dir90.jsonl", "dash_dir180.jsonl", "turn_rest.jsonl", "turn_speed.jsonl"]
CMD = re.compile(r"^\((kick|dash|turn) (-?[0-9.]+)(?: (-?[0-9.]+))?\)")


def state(ball, p):
    return [p["x"], p["y"], p["vx"], p["vy"], p["body"], ball["x"], ball["y"], ball["vx"], ball["vy"]]


def main():
    print("# file\tstep\tcmd\targ1\targ2\tpx\tpy\tpvx\tpvy\tbody\tbx\tby\tbvx\tbvy"
          "\tnpx\tnpy\tnpvx\tnpvy\tnbody\tnbx\tnby\tnbvx\tnbvy")
    for name in FILES:
        with open(f"{sys.argv[1]}/{name}") as f:
            rows = [json.loads(line) for line in f][1:]
        for cur, nxt in zip(rows, rows[1:]):
            cmd = (cur.get("cmd") or {}).get("l1")
            if not cmd:
                continue
            m = CMD.match(cmd)
            if not m:
                continue
            if "(collision none)" not in (nxt.get("sense_body") or {}).get("l1", "(collision none)"):
                continue
            at = cur.get("after_trainer") or {"ball": cur["ball"], "players": cur["players"]}
            before = state(at["ball"], at["players"]["l1"])
            after = state(nxt["ball"], nxt["players"]["l1"])
            arg2 = m.group(3) if m.group(3) is not None else "0"
            print("\t".join([name, str(cur["step"]), m.group(1), m.group(2), arg2] +
                            [repr(v) for v in before + after]))


if __name__ == "__main__":
    main()
