#!/bin/bash
# A distributed nutate mc campaign under Slurm (docs/monte-carlo.md, "On a
# cluster").  Submit from the nutate source directory:
#
#     sbatch configs/mc/mc.sbatch                 # 100,000 runs
#     sbatch --export=ALL,RUNS=1000000 configs/mc/mc.sbatch
#
# Each MPI rank flies its share of the runs in its own process (one run at
# a time); rank 0 gathers the rows and writes the files.  The job is safe
# to requeue or resubmit: --resume keeps the rows an earlier, interrupted
# job wrote and flies the others, and the result is the same file.
#
#SBATCH --job-name=nutate-mc
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --requeue
#SBATCH --output=nutate-mc-%j.log

set -euo pipefail

NUTATE_BUILD=${NUTATE_BUILD:-$PWD/build-mpi}  # meson setup build-mpi -Dmpi=true
CONFIG=${CONFIG:-configs/mc/steep-low.ini}
RUNS=${RUNS:-100000}
OUT=${OUT:-$PWD/mc-$(basename "$CONFIG" .ini)-$RUNS}

# The plugins must be found on every node: a shared file system, or an
# installed nutate (then drop this line).
export NUTATE_PLUGIN_PATH=$NUTATE_BUILD/plugins

# srun starts the ranks through PMIx (or --mpi=pmi2, as your site's Open
# MPI was built); `mpirun -n $SLURM_NTASKS ...` works as well.  When the
# time limit comes, Slurm sends SIGTERM: every rank stops, rank 0 writes
# the rows so far, and the resubmitted job goes on from there.
srun --mpi=pmix "$NUTATE_BUILD/core/nutate" mc "$CONFIG" -n "$RUNS" \
	-o "$OUT" --resume --no-plot
