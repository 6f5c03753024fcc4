#!/usr/bin/env bash
# The demo: a short match of two fullback-player teams.
#   scripts/play-match.sh BUILD_DIR
# Uses rcssserver when it is on PATH (or $RCSSSERVER points to it), else BUILD_DIR's built-in
# simulator fullback-sim, in synch mode; otherwise says what to start. Prints the final score.
# Environment: HALF (half length in seconds, default 30 = 2x300 cycles), PORT (default 6000),
# SYNCH (true/false, default true), PLAYERS (per team, default 11), OUT (log dir, default a
# temp dir), LEFT/RIGHT (team names), SERVER_ARGS (extra server::name=value options),
# LEFT_ARGS/RIGHT_ARGS (extra fullback-player options for each team, e.g. --team-config FILE),
# COACH (true/false, default true: each team's online coach, fullback-coach when it is built),
# BELIEFS (true/false, default true: players record their world model in OUT/beliefs, and the
# replay OUT/match.html, written by fullback-replay when it is built, draws it).
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../build}"
build="$(cd "$build" 2>/dev/null && pwd)" || { echo "play-match: build dir '${1:-}' not found" >&2; exit 1; }
half="${HALF:-30}"
port="${PORT:-6000}"
synch="${SYNCH:-true}"
players="${PLAYERS:-11}"
left="${LEFT:-FullbackL}"
right="${RIGHT:-FullbackR}"
coach_arg=()
[ "${COACH:-true}" = true ] && coach_arg=(--coach)
belief_arg=()

player="$build/bin/fullback-player"
[ -x "$player" ] || player="$(find "$build" -name fullback-player -type f -perm -u+x 2>/dev/null | head -1)"
if [ -z "$player" ] || [ ! -x "$player" ]; then
  echo "play-match: fullback-player is not built in $build (cmake --build $build --target fullback-player)" >&2
  exit 1
fi

server="${RCSSSERVER:-}"
[ -n "$server" ] || server="$(command -v rcssserver 2>/dev/null || true)"
kind=rcssserver
if [ -z "$server" ]; then
  kind=fullback-sim
  server="$build/bin/fullback-sim"
  [ -x "$server" ] || server="$(find "$build" -name fullback-sim -type f -perm -u+x 2>/dev/null | head -1)"
fi
if [ -z "$server" ] || [ ! -x "$server" ]; then
  cat >&2 <<MSG
play-match: no simulator found. Either
  * install rcssserver 19 and put it on PATH (or set RCSSSERVER=/path/to/rcssserver), or
  * build the built-in simulator: cmake --build $build --target fullback-sim
then run this script again. To play by hand, start a server on port $port in synch mode and run
  $here/start-team.sh -p $port -t $left -b $player
  $here/start-team.sh -p $port -t $right -b $player
MSG
  exit 2
fi

out="${OUT:-$(mktemp -d "${TMPDIR:-/tmp}/fullback-match.XXXXXX")}"
mkdir -p "$out/conf"
if [ "${BELIEFS:-true}" = true ]; then
  mkdir -p "$out/beliefs"
  belief_arg=(--belief-log "$out/beliefs")
fi
echo "play-match: $kind ($server), ${half}s halves, synch_mode=$synch, logs in $out"

# rcssserver creates its config files in RCSS_CONF_DIR: a fresh one per run (docs/protocol.md §13).
RCSS_CONF_DIR="$out/conf" "$server" \
  server::synch_mode="$synch" server::auto_mode=true \
  server::connect_wait=100 server::kick_off_wait=5 server::game_over_wait=5 \
  server::half_time="$half" server::nr_normal_halfs=2 server::nr_extra_halfs=0 server::penalty_shoot_outs=false \
  server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
  server::game_logging=true server::game_log_dir="$out" server::game_log_fixed=true \
  server::game_log_fixed_name=match server::game_log_dated=false server::game_log_compression=0 \
  server::text_logging=false ${SERVER_ARGS:-} >"$out/server.log" 2>&1 &
server_pid=$!
trap 'kill -INT $server_pid 2>/dev/null' INT TERM

# Wait for the server's player port to take datagrams before the teams come.
sleep 0.5
"$here/start-team.sh" -p "$port" -t "$left" -n "$players" -b "$player" -l "$out/left" "${coach_arg[@]}" "${belief_arg[@]}" ${LEFT_ARGS:-} >"$out/left.out" 2>&1 &
left_pid=$!
sleep 1.5   # the left team connects first and gets side l
"$here/start-team.sh" -p "$port" -t "$right" -n "$players" -b "$player" -l "$out/right" "${coach_arg[@]}" "${belief_arg[@]}" ${RIGHT_ARGS:-} >"$out/right.out" 2>&1 &
right_pid=$!

wait "$server_pid"
server_rc=$?
for _ in $(seq 100); do  # players leave at time_over; give them 10 s at most
  kill -0 "$left_pid" 2>/dev/null || kill -0 "$right_pid" 2>/dev/null || break
  sleep 0.1
done
kill -TERM "$left_pid" "$right_pid" 2>/dev/null
wait "$left_pid" 2>/dev/null
wait "$right_pid" 2>/dev/null

cat "$out/left.out" "$out/right.out" | grep -E '^fullback-(player|coach)' || true
score="$(grep -E 'Score: *[0-9]+ *- *[0-9]+' "$out/server.log" | tail -1 | sed -E 's/.*Score: *([0-9]+) *- *([0-9]+).*/\1 \2/')"
if [ -z "$score" ]; then
  echo "play-match: the server ended (code $server_rc) without a final score; see $out/server.log" >&2
  exit 1
fi
set -- $score
echo "Final score: $left $1 - $2 $right"
[ -f "$out/match.rcg" ] || exit 0
echo "Game log: $out/match.rcg"
replay="$build/bin/fullback-replay"
if [ -x "$replay" ]; then
  beliefs=()
  [ "${#belief_arg[@]}" -gt 0 ] && beliefs=(--beliefs "$out/beliefs")
  if "$replay" "$out/match.rcg" -o "$out/match.html" "${beliefs[@]}" -q; then
    echo "Replay: $out/match.html (open it in a browser; click a player to see what he believed)"
  fi
else
  echo "play-match: no replay (fullback-replay is not built in $build)"
fi
