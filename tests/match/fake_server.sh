#!/bin/sh
# Stands in for a match server in the runner's tests: prints the final score rcssserver-style.
# The score comes from FAKE_SCORE_<port> in the environment file the test writes.
port=6000
for a in "$@"; do case "$a" in server::port=*) port="${a#server::port=}";; esac; done
sleep 0.2
echo "Kick_off_left"
echo "A player disconnected : (FakeR 3)" >&2
echo "Game Over. Exiting..."
echo "	Score: 2 - ${FAKE_RIGHT_GOALS:-1}"
