#!/usr/bin/env bash
# ctest `slurm_series` (label slurm): a 4-match short series on fullback-sim through a one-node
# Slurm cluster started on this machine (scripts/slurm-local.sh), then the same series on the
# local backend; both must play every match and write reports of the same shape. Skipped
# (exit 77) when Slurm is not installed, unless FULLBACK_REQUIRE_SLURM=1 (scripts/test-slurm.sh).
# Stops everything it started, also when it fails.
#
#   slurm_series_test.sh SOURCE_DIR BIN_DIR FULLBACK_SIM [WORK_DIR]
# WORK_DIR (default: a new temporary folder, removed at the end) keeps both series' output.
set -euo pipefail
src="$1"; bin="$2"; sim="$3"; keep="${4:-}"

for b in slurmctld slurmd munged sbatch squeue; do
  if ! command -v "$b" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$b" ]; then
    echo "SKIP: Slurm is not installed ($b missing; apt-get install slurm-wlm munge)"
    [ "${FULLBACK_REQUIRE_SLURM:-0}" = 1 ] && exit 1  # scripts/test-slurm.sh: a failure there
    exit 77
  fi
done

if [ -n "$keep" ]; then work="$keep"; rm -rf "$work/cluster" "$work/slurm" "$work/local"; mkdir -p "$work"
else work="$(mktemp -d /tmp/fullback-slurm-test.XXXXXX)"; fi
cluster="$work/cluster"
# A controller port of its own, so that a cluster someone else started here is not touched.
export FULLBACK_SLURM_PORT=$(( 20000 + ($$ % 500) * 2 ))
cleanup() {
  "$src/scripts/slurm-local.sh" stop "$cluster" || true
  [ -n "$keep" ] || rm -rf "$work"
}
trap cleanup EXIT

eval "$("$src/scripts/slurm-local.sh" start "$cluster")"
echo "cluster: SLURM_CONF=$SLURM_CONF"
sinfo

team() {  # a team of the built-in fullback-player, through the repo's start script
  echo "$src/scripts/start-team.sh -h {host} -p {port} -t $1 -b $bin/fullback-player -l {logdir}"
}
series=(-n 4 --half-time 5 --alternate-sides --timeout 300 --server "$sim"
        --left "$(team Alpha)" --right "$(team Beta)" --left-name Alpha --right-name Beta)

start=$(date +%s)
"$bin/fullback-match" "${series[@]}" --out "$work/slurm" --base-port 26100 --backend slurm --slurm-cpus 1 --slurm-time 00:10:00 \
  --slurm-poll 1
echo "slurm backend: $(( $(date +%s) - start )) s"
start=$(date +%s)
"$bin/fullback-match" "${series[@]}" --out "$work/local" --backend local -j 2 --base-port 27100
echo "local backend: $(( $(date +%s) - start )) s"

for i in 0 1 2 3; do
  for f in result.toml server.log "match_$i.rcg"; do
    [ -s "$work/slurm/match_$i/$f" ] || { echo "FAIL: slurm series has no match_$i/$f"; exit 1; }
  done
done

/usr/bin/python3 - "$work/slurm/summary.json" "$work/local/summary.json" <<'EOF'
import json, sys

def shape(v):
    """Keys and value types, not values: the two series play different matches."""
    if isinstance(v, dict):
        # Distributions are keyed by goal counts, which differ between series.
        if v and all(k.lstrip("-").isdigit() for k in v):
            return "distribution"
        return {k: shape(x) for k, x in v.items()}
    if isinstance(v, list):
        return [shape(v[0])] if v else []
    if isinstance(v, bool) or v is None:
        return type(v).__name__
    return "number" if isinstance(v, (int, float)) else type(v).__name__

slurm, local = (json.load(open(p)) for p in sys.argv[1:3])
ok = True
for name, s in (("slurm", slurm), ("local", local)):
    matches = s.get("matches", [])
    valid = [m for m in matches if m.get("valid")]
    print(f"{name}: {len(matches)} matches, {len(valid)} valid")
    if len(matches) != 4 or len(valid) != 4:
        print(f"FAIL: the {name} series did not play 4 valid matches:", [m.get("invalid_reason") for m in matches])
        ok = False
if shape(slurm) != shape(local):
    print("FAIL: the reports differ in shape")
    print("slurm:", json.dumps(shape(slurm), sort_keys=True))
    print("local:", json.dumps(shape(local), sort_keys=True))
    ok = False
sys.exit(0 if ok else 1)
EOF
echo "PASS: the slurm and local series give reports of the same shape"
