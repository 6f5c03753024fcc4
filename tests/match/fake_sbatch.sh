#!/bin/sh
# Stands in for sbatch in the slurm backend's tests: queues the array's tasks and runs them one
# after another in the background, as a one-node cluster would, and prints the job id
# (--parsable). fake_squeue.sh lists what is still queued. Environment:
#   FAKE_SLURM_DIR        state folder (job counter, queue, sbatch.log with every command line)
#   FAKE_SLURM_LOSE_ONCE  match index whose first attempt is lost (a node failure)
#   FAKE_SLURM_LOSE       match index that is lost on every attempt
#   FAKE_SLURM_REFUSE     when set, refuse the job like sbatch does a bad partition
#   FAKE_SLURM_HOLD       when set, the tasks stay queued until fake_scancel.sh cancels them
state="${FAKE_SLURM_DIR:?}"
mkdir -p "$state/queue"
echo "$*" >> "$state/sbatch.log"
if [ -n "${FAKE_SLURM_REFUSE:-}" ]; then
  echo "sbatch: error: Batch job submission failed: Invalid partition name specified" >&2
  exit 1
fi
array=""; output=""
while [ $# -gt 0 ]; do
  case "$1" in
    --array=*) array="${1#--array=}";;
    --output=*) output="${1#--output=}";;
    --*) ;;
    *) break;;
  esac
  shift
done
script="$1"; list="$2"; attempt="$3"
last="${array%%%*}"; last="${last#0-}"
job=$(( $(cat "$state/job" 2>/dev/null || echo 0) + 1 ))
echo "$job" > "$state/job"
for k in $(seq 0 "$last"); do echo "$job $k" > "$state/queue/${job}_$k"; done
if [ -n "${FAKE_SLURM_HOLD:-}" ]; then echo "$job"; exit 0; fi
(
  for k in $(seq 0 "$last"); do
    index=$(sed -n "$((k + 1))p" "$list" | cut -d' ' -f2)  # "ITEM INDEX SPEC"
    out=$(echo "$output" | sed "s/%A/$job/; s/%a/$k/")
    if [ "$index" = "${FAKE_SLURM_LOSE:-x}" ] || { [ "$index" = "${FAKE_SLURM_LOSE_ONCE:-x}" ] && [ "$attempt" = 1 ]; }; then
      echo "slurmstepd: error: *** JOB $job ON fake CANCELLED DUE TO NODE FAILURE ***" > "$out"
    else
      SLURM_ARRAY_JOB_ID=$job SLURM_JOB_ID=$job SLURM_ARRAY_TASK_ID=$k sh "$script" "$list" "$attempt" > "$out" 2>&1
    fi
    rm -f "$state/queue/${job}_$k"
  done
) > /dev/null 2>&1 &
echo "$job"
