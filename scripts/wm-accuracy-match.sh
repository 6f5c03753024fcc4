#!/usr/bin/env bash
# One synch match with fullstate on both sides in which every Fullback player (left side) writes
# its world model's error against the fullstate truth, then the team's play-on summary
# (fullback-wm-accuracy --summarize ... --play-on; docs/team_talk.md).
#   scripts/wm-accuracy-match.sh BUILD_DIR OUT_DIR
# Environment: SERVER (default BUILD_DIR/bin/fullback-sim; rcssserver works the same), HALF
# (half length in seconds, default 150 = 2 x 1500 cycles), PORT (default 6100), TEAM (team file,
# default config/teams/default.toml), LEFT_ARGS (extra fullback-player options, e.g.
# --no-team-talk), RIGHT (the opponent's command with {host} {port}; default the same team
# file, also writing its CSVs).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$(cd "${1:?usage: wm-accuracy-match.sh BUILD_DIR OUT_DIR}" && pwd)" || exit 1
out="${2:?usage: wm-accuracy-match.sh BUILD_DIR OUT_DIR}"
server="${SERVER:-$build/bin/fullback-sim}"
half="${HALF:-150}"
port="${PORT:-6100}"
team="${TEAM:-$here/../config/teams/default.toml}"
mkdir -p "$out/left" "$out/right" "$out/conf"
RCSS_CONF_DIR="$out/conf" "$server" server::synch_mode=true server::auto_mode=true \
  server::connect_wait=300 server::kick_off_wait=20 server::game_over_wait=5 \
  server::half_time="$half" server::nr_normal_halfs=2 server::nr_extra_halfs=0 server::penalty_shoot_outs=false \
  server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
  server::fullstate_l=true server::fullstate_r=true \
  server::game_logging=true server::game_log_dir="$out" server::game_log_fixed=true \
  server::game_log_fixed_name=match server::game_log_dated=false server::game_log_compression=0 \
  server::text_logging=false >"$out/server.log" 2>&1 &
server_pid=$!
sleep 0.5
"$build/bin/fullback-team" --team "$team" --port "$port" --team-name FullbackL -- \
  --wm-accuracy-dir "$out/left" ${LEFT_ARGS:-} >"$out/left.out" 2>&1 &
left_pid=$!
sleep 2   # the left team connects first and gets side l
right="${RIGHT:-}"
[ -n "$right" ] || right="$build/bin/fullback-team --team $team --host {host} --port {port} --team-name FullbackR -- --wm-accuracy-dir $out/right"
right="${right//\{host\}/127.0.0.1}"
right="${right//\{port\}/$port}"
bash -c "$right" >"$out/right.out" 2>&1 &
right_pid=$!
wait "$server_pid"
sleep 3
kill -TERM "$left_pid" "$right_pid" 2>/dev/null
wait "$left_pid" "$right_pid" 2>/dev/null
grep -E 'Score' "$out/server.log" | tail -1
args=()
for f in "$out"/left/*.wm.csv; do [ -f "$f" ] && args+=(--summarize "$f"); done
[ "${#args[@]}" -gt 0 ] || { echo "wm-accuracy-match: no accuracy files in $out/left" >&2; exit 1; }
"$build/bin/fullback-wm-accuracy" "${args[@]}" --play-on | tee "$out/summary.txt"
