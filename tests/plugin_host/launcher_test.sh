#!/usr/bin/env bash
# fullback-team starts 11 players, goalie first, each with --team-config and the options
# fullback-player accepts (--team, --host, --port, --version, --goalie for the goalie), then the
# online coach (--team-config, --team, --host, --port = player port + 2) unless --no-coach.
# Usage: launcher_test.sh <fullback-team> <team file>
set -euo pipefail
launcher="$1"; team="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/fake-player" <<'PLAYER'
#!/usr/bin/env bash
echo "$*" >> "$(dirname "$0")/calls.txt"
PLAYER
chmod +x "$tmp/fake-player"
cat > "$tmp/fake-coach" <<'COACH'
#!/usr/bin/env bash
echo "$*" >> "$(dirname "$0")/coach_calls.txt"
COACH
chmod +x "$tmp/fake-coach"
"$launcher" --team "$team" --player "$tmp/fake-player" --coach "$tmp/fake-coach" --interval-ms 20 --port 6111 --team-name Probe 2> "$tmp/launcher.err" \
  || { echo "launcher failed"; cat "$tmp/launcher.err"; cat "$tmp/calls.txt"; exit 1; }
n=$(wc -l < "$tmp/calls.txt")
[ "$n" -eq 11 ] || { echo "expected 11 players, got $n"; cat "$tmp/calls.txt"; exit 1; }
# The goalie (player 1 in the shipped team) starts first: judged from --dry-run's ordered list,
# since the fake players append to calls.txt concurrently (in any order on a loaded machine).
"$launcher" --team "$team" --player "$tmp/fake-player" --coach "$tmp/fake-coach" --dry-run --port 6111 > "$tmp/dry.txt"
head -n1 "$tmp/dry.txt" | grep -q -- "--goalie" || { echo "goalie not first"; cat "$tmp/dry.txt"; exit 1; }
tail -n1 "$tmp/dry.txt" | grep -q -- "fake-coach .*--port 6113$" || { echo "coach not last on port + 2"; cat "$tmp/dry.txt"; exit 1; }
"$launcher" --team "$team" --player "$tmp/fake-player" --coach "$tmp/fake-coach" --dry-run --port 6111 --coach-port 7777 \
  | tail -n1 | grep -q -- "--port 7777$" || { echo "--coach-port not used"; exit 1; }
# --belief-log DIR goes to every player, not to the coach.
"$launcher" --team "$team" --player "$tmp/fake-player" --coach "$tmp/fake-coach" --dry-run --port 6111 --belief-log "$tmp/bel" > "$tmp/dry_bel.txt"
[ "$(grep -c -- "fake-player .*--belief-log $tmp/bel" "$tmp/dry_bel.txt")" -eq 11 ] || { echo "--belief-log not given to 11 players"; cat "$tmp/dry_bel.txt"; exit 1; }
tail -n1 "$tmp/dry_bel.txt" | grep -vq -- "--belief-log" || { echo "--belief-log given to the coach"; cat "$tmp/dry_bel.txt"; exit 1; }
[ "$(grep -c -- "--goalie" "$tmp/calls.txt")" -eq 1 ] || { echo "one goalie expected"; cat "$tmp/calls.txt"; exit 1; }
abs_team="$(cd "$(dirname "$team")" && pwd)/$(basename "$team")"
[ "$(grep -c -- "^--team-config $abs_team --team Probe --host 127.0.0.1 --port 6111 --version 19" "$tmp/calls.txt")" -eq 11 ] \
  || { echo "unexpected arguments"; cat "$tmp/calls.txt"; exit 1; }
[ "$(grep -c -- "^--team-config $abs_team --team Probe --host 127.0.0.1 --port 6113$" "$tmp/coach_calls.txt")" -eq 1 ] \
  || { echo "coach not started once with the team file and port + 2"; cat "$tmp/coach_calls.txt"; exit 1; }
# -n 3 starts three; a broken team file is refused with its position.
rm "$tmp/calls.txt"
rm "$tmp/coach_calls.txt"
"$launcher" --team "$team" --player "$tmp/fake-player" --coach "$tmp/fake-coach" --no-coach --interval-ms 0 -n 3 2> "$tmp/launcher.err" \
  || { echo "launcher -n 3 failed"; cat "$tmp/launcher.err"; exit 1; }
[ "$(wc -l < "$tmp/calls.txt")" -eq 3 ] || { echo "-n 3 did not start 3"; cat "$tmp/launcher.err"; exit 1; }
[ ! -e "$tmp/coach_calls.txt" ] || { echo "--no-coach started the coach"; exit 1; }
printf '[team]\nname = "X"\nbogus = 1\n' > "$tmp/bad.toml"
if out=$("$launcher" --team "$tmp/bad.toml" --player "$tmp/fake-player" 2>&1); then echo "bad team file accepted"; exit 1; fi
echo "$out" | grep -q "bad.toml:3:1: unknown key 'bogus' in \[team\]" || { echo "unexpected error: $out"; exit 1; }
echo "launcher test passed"
