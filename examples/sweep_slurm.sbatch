#!/bin/bash
# A sweep as a Slurm job array (docs/sweep-format.md): every array task runs one shard
# (the runs with index % N == I) into one results directory on a shared file system, each
# with a journal of its own; a second job, started when the whole array has succeeded,
# merges the journals into summary.csv, timing.csv and report.html.
#
#   jid=$(sbatch --parsable examples/sweep_slurm.sbatch data/sweeps/reach_sensitivity.xml results)
#   sbatch --dependency=afterok:$jid --array=0 --export=ALL,MYOSPACE_MERGE=1 \
#          examples/sweep_slurm.sbatch data/sweeps/reach_sensitivity.xml results
#
# A task that is killed (time limit, preemption, a lost node) is resumed by resubmitting
# it: runs in its journal are not rerun. Under MPI instead, one job:
#   srun -n 64 build/tools/myospace sweep SWEEP.xml -o DIR     (or mpirun -n 64 ...)
#SBATCH --job-name=myospace-sweep
#SBATCH --array=0-15
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=sweep-%A_%a.log
set -euo pipefail
sweep_file=${1:?usage: sbatch sweep_slurm.sbatch SWEEP.xml RESULTS_DIR}
results=${2:?usage: sbatch sweep_slurm.sbatch SWEEP.xml RESULTS_DIR}
myospace=${MYOSPACE:-build/tools/myospace}

if [ -n "${MYOSPACE_MERGE:-}" ]; then
  exec "$myospace" sweep "$sweep_file" -o "$results" --merge
fi
exec "$myospace" sweep "$sweep_file" -o "$results" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --progress-interval 60
