#!/usr/bin/env python3
"""Makes the trimmed match transcripts in this folder from full recorded ones.

    trim_match.py SOURCE.txt DEST.txt [WINDOW]

Keeps, in the original order:
  * the first 40 lines (init reply, server_param, player_param, player types, ...),
  * every line that shows a message feature not seen before in the file (message kind,
    hear sender, see object forms and markers, fullstate flags, sense_body states,
    command sequence of a send line, ...),
  * a contiguous window of WINDOW (default 200) lines from the middle of the match.
"""
import re
import sys

NUM = re.compile(r"-?[0-9][0-9.e+-]*")


def features(line):
    kind, _, msg = line.partition(" ")
    head = msg[1:].split(" ", 1)[0].rstrip(")")
    out = {kind + ":" + head}
    if kind == "send":
        out.add("send:" + "".join(re.findall(r"\(([a-z_]+)", msg)))
        return out
    if head == "see":
        for obj in re.findall(r"\(\(([^)]*)\)([^()]*)\)", msg):
            name, fields = obj
            parts = fields.split()
            nums = [p for p in parts if NUM.fullmatch(p)]
            marks = "".join(p for p in parts if not NUM.fullmatch(p))
            form = name.split(" ")[0]
            if form == "p":
                form += "team" if '"' in name else ""
                form += "unum" if re.search(r'" \d', name) else ""
                form += "goalie" if "goalie" in name else ""
            out.add("see:%s:%d:%s" % (form, len(nums), marks))
    elif head == "fullstate":
        out.add("fs:pmode:" + re.search(r"\(pmode ([a-z_]+)", msg).group(1))
        for flags in re.findall(r"\(stamina [^)]*\)([^()]*)\)", msg):
            out.add("fs:flags:" + flags.strip())
        for arm in re.findall(r"\(p [lr] [^)]*\)((?: [-0-9.e]+)+) \(focus", msg):
            out.add("fs:nums:%d" % len(arm.split()))
    elif head == "sense_body":
        for item in ("collision", "card", "target", "view_mode"):
            m = re.search(r"\(" + item + r" ([^)]*)", msg)
            if m:
                out.add("sb:%s:%s" % (item, NUM.sub("N", m.group(1))))
        m = re.search(r"\(expires (\d+)\)", msg)
        if m and m.group(1) != "0":
            out.add("sb:arm_expires")
        m = re.search(r"\(charged (\d+)\)", msg)
        if m and m.group(1) != "0":
            out.add("sb:charged")
    elif head == "hear":
        parts = msg.split(" ")
        sender = parts[2] if len(parts) > 2 else ""
        if NUM.fullmatch(sender):
            sender = "dir " + (parts[3] if len(parts) > 3 else "")
        if sender == "referee":
            sender += " " + re.sub(r"\d+", "N", parts[3].rstrip(")"))
        if sender.startswith("(p"):
            sender = "(p goalie" if "goalie" in msg else "(p"
        out.add("hear:" + sender + (":partial" if not msg.rstrip().endswith('")') and '"' not in msg else ""))
    return out


def main():
    src, dst = sys.argv[1], sys.argv[2]
    window = int(sys.argv[3]) if len(sys.argv) > 3 else 200
    with open(src, encoding="latin-1", newline="\n") as f:
        lines = f.read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    mid = len(lines) // 2
    keep = []
    seen = set()
    for i, line in enumerate(lines):
        feats = features(line)
        new = not feats <= seen
        seen |= feats
        if i < 40 or new or mid <= i < mid + window:
            keep.append(line)
    with open(dst, "w", encoding="latin-1", newline="\n") as f:
        f.write("\n".join(keep) + "\n")
    print("%s: kept %d of %d lines" % (dst, len(keep), len(lines)))


if __name__ == "__main__":
    main()
