#!/usr/bin/env bash
# Playing-strength regression check: a short series of the default team against the starter
# team on fullback-sim. Fails when the default team no longer wins more matches than it loses,
# or no longer scores more than it concedes, or a match is invalid.
#   strength_series.sh BIN_DIR SOURCE_DIR OUT_DIR [MATCHES] [HALF_TIME_S] [BASE_PORT]
set -euo pipefail
bin="$1"; src="$2"; out="$3"; matches="${4:-2}"; half="${5:-60}"; port="${6:-27400}"

rm -rf "$out"
mkdir -p "$out"
team="$bin/fullback-team"
"$bin/fullback-match" -n "$matches" -j 1 --half-time "$half" --alternate-sides --base-port "$port" \
  --server "$bin/fullback-sim" --out "$out" --left-name default --right-name starter \
  --left "$team --team $src/config/teams/default.toml --host {host} --port {port} --team-name FullbackDefault" \
  --right "$team --team $src/config/teams/starter.toml --host {host} --port {port} --team-name Starter" \
  > "$out/console.txt" 2>&1 || { cat "$out/console.txt"; echo "strength: fullback-match failed"; exit 1; }

summary="$out/summary.json"
field() { sed -n "s/.*\"$1\": \([-0-9.]*\).*/\1/p" "$summary" | head -1; }
played=$(field played); valid=$(field valid); wins=$(field wins); losses=$(field losses); draws=$(field draws)
gf=$(field avg_goals_for); ga=$(field avg_goals_against)
echo "strength: default vs starter, $matches x $((2 * half * 10)) cycles: W/D/L $wins/$draws/$losses," \
     "goals a match $gf : $ga (valid $valid of $played)"
fail=0
[ "$valid" = "$played" ] || { echo "strength: $((played - valid)) invalid match(es), see $out"; fail=1; }
[ "$wins" -gt "$losses" ] || { echo "strength: the default team no longer wins more than it loses"; fail=1; }
awk -v f="$gf" -v a="$ga" 'BEGIN { exit !(f > a) }' || { echo "strength: the default team no longer outscores the starter team"; fail=1; }
exit "$fail"
