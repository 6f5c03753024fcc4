#!/bin/sh
# Stands in for scancel in the slurm backend's tests: logs its arguments (job ids) to
# scancel.log and takes those jobs' tasks out of the queue (see fake_sbatch.sh).
state="${FAKE_SLURM_DIR:?}"
echo "$*" >> "$state/scancel.log"
for job in "$@"; do rm -f "$state/queue/${job}_"*; done
exit 0
