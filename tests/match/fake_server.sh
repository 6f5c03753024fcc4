#!/bin/sh
# Stands in for a match server in the runner's tests: prints the final score rcssserver-style.
# FAKE_RIGHT_GOALS sets the right team's goals; FAKE_RCG, when set, is copied to where the
# runner's options put the game log (game_log_dir/game_log_fixed_name.rcg), as rcssserver would write it.
port=6000
logdir=.
logname=rcssserver
for a in "$@"; do
  case "$a" in
    server::port=*) port="${a#server::port=}";;
    server::game_log_dir=*) logdir="${a#server::game_log_dir=}";;
    server::game_log_fixed_name=*) logname="${a#server::game_log_fixed_name=}";;
  esac
done
sleep 0.2
[ -n "${FAKE_RCG:-}" ] && cp "$FAKE_RCG" "$logdir/$logname.rcg"
echo "Kick_off_left"
echo "A player disconnected : (FakeR 3)" >&2
echo "Game Over. Exiting..."
echo "	Score: 2 - ${FAKE_RIGHT_GOALS:-1}"
