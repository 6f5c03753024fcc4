#!/usr/bin/env bash
# Starts one team of fullback-players (like helios-base's start.sh): the goalie first, then,
# once the goalie has its init reply, the other players at once; optionally the online coach
# (fullback-coach next to the player binary, given the players' --team-config if any; else the
# minimal coach of fullback-player --coach).
# Logs go to a directory; the script waits for all of them and forwards SIGINT/SIGTERM.
#
#   start-team.sh [-h HOST] [-p PORT] [-t TEAM] [-n NUM_PLAYERS] [--goalie-first|--no-goalie]
#                 [--coach] [-b PLAYER_BINARY] [-l LOG_DIR] [extra fullback-player args...]
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
host=127.0.0.1
port=6000
team=Fullback
num=11
goalie=1
coach=0
coach_port=""
bin="${FULLBACK_PLAYER:-}"
logdir=""
extra=()

usage() {
  sed -n '2,8p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  echo "  --coach-port PORT  online coach port (default PORT+2)"
}

while [ $# -gt 0 ]; do
  case "$1" in
    -h|--host) host="$2"; shift 2 ;;
    -p|--port) port="$2"; shift 2 ;;
    -t|--team) team="$2"; shift 2 ;;
    -n|--num) num="$2"; shift 2 ;;
    --goalie-first) goalie=1; shift ;;
    --no-goalie) goalie=0; shift ;;
    --coach) coach=1; shift ;;
    --coach-port) coach_port="$2"; shift 2 ;;
    -b|--bin) bin="$2"; shift 2 ;;
    -l|--log-dir) logdir="$2"; shift 2 ;;
    --help) usage; exit 0 ;;
    --) shift; extra+=("$@"); break ;;
    *) extra+=("$1"); shift ;;
  esac
done

if [ -z "$bin" ]; then
  for c in "$here/../build/bin/fullback-player" "$(command -v fullback-player 2>/dev/null)"; do
    if [ -n "$c" ] && [ -x "$c" ]; then bin="$c"; break; fi
  done
fi
if [ -z "$bin" ] || [ ! -x "$bin" ]; then
  echo "start-team: fullback-player not found; pass -b PATH or set FULLBACK_PLAYER" >&2
  exit 1
fi
case "$num" in ''|*[!0-9]*) echo "start-team: -n needs a number 1..11" >&2; exit 1 ;; esac
if [ "$num" -lt 1 ] || [ "$num" -gt 11 ]; then echo "start-team: -n needs a number 1..11" >&2; exit 1; fi
[ -n "$logdir" ] || logdir="$(mktemp -d "${TMPDIR:-/tmp}/fullback-team-$team.XXXXXX")"
mkdir -p "$logdir" || exit 1
[ -n "$coach_port" ] || coach_port=$((port + 2))

pids=()
stop_all() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
}
trap 'stop_all' INT TERM

start_player() {  # $1 = index (for the output file), rest = extra args
  local i="$1"; shift
  "$bin" --host "$host" --port "$port" --team "$team" --log-dir "$logdir" "$@" "${extra[@]}" \
    >"$logdir/player-$i.out" 2>"$logdir/player-$i.err" &
  pids+=($!)
}

first=1
if [ "$goalie" = 1 ]; then
  start_player 1 --goalie
  # The player opens <team>-<unum>.log right after its init reply: wait for it (at most 5 s).
  for _ in $(seq 50); do
    ls "$logdir/$team"-*.log >/dev/null 2>&1 && break
    kill -0 "${pids[0]}" 2>/dev/null || break
    sleep 0.1
  done
  first=2
fi
for i in $(seq "$first" "$num"); do start_player "$i"; done
if [ "$coach" = 1 ]; then
  coach_bin="${FULLBACK_COACH:-$(dirname "$bin")/fullback-coach}"
  if [ -x "$coach_bin" ]; then
    team_config=()
    for ((i = 0; i < ${#extra[@]}; i++)); do
      [ "${extra[$i]}" = --team-config ] && [ $((i + 1)) -lt ${#extra[@]} ] && team_config=(--team-config "${extra[$((i + 1))]}")
    done
    "$coach_bin" "${team_config[@]}" --host "$host" --port "$coach_port" --team "$team" \
      >"$logdir/coach.out" 2>"$logdir/coach.err" &
  else
    "$bin" --coach --host "$host" --port "$coach_port" --team "$team" --log-dir "$logdir" \
      >"$logdir/coach.out" 2>"$logdir/coach.err" &
  fi
  pids+=($!)
fi

status=0
for p in "${pids[@]}"; do
  wait "$p"
  rc=$?
  # 0 = normal end; 5 = server gone (it exits right after the game), also fine here.
  if [ "$rc" != 0 ] && [ "$rc" != 5 ]; then status=1; fi
done
wait 2>/dev/null
cat "$logdir"/player-*.out "$logdir"/coach.out 2>/dev/null
exit "$status"
