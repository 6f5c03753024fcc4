#!/bin/sh
# Stands in for squeue in the slurm backend's tests: "<array job> <task>" per queued task
# (what `squeue --me -h -r -o '%F %K'` prints); see fake_sbatch.sh.
cat "${FAKE_SLURM_DIR:?}"/queue/* 2>/dev/null
exit 0
