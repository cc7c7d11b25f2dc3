#!/usr/bin/env bash
# A vmc sweep over several nodes of a SLURM cluster: one MPI rank per node, one thread per core.
#
#   sbatch examples/slurm/sweep.sbatch configs/sweep-stupid-walking.toml /shared/results/walk.csv
#
# Shared filesystem required. Every rank writes its journal beside the output CSV
# (OUT.journal.RANK.*) and rank 0 merges them into the CSV at the end, so the output's folder and
# the spec must be the same files on every node (NFS, Lustre, GPFS, BeeGFS...), not a node-local
# /tmp or $TMPDIR. The vmc binary must run on every node (same path on the shared filesystem, or
# installed at the same place on each). A job killed by its time limit keeps its journals: submit
# the same command again with --resume (set RESUME=1) and only the missing points are computed.
#
# Ranks take chunks of points dynamically from a counter in rank 0's memory (an MPI window), so
# nodes of unequal speed and points of unequal cost stay balanced; the CSV is byte-identical
# whatever the number of nodes. Adjust the #SBATCH lines to your cluster (partition, account).
#SBATCH --job-name=vmc-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=02:00:00
#SBATCH --output=vmc-sweep-%j.log
set -euo pipefail

spec=${1:?usage: sbatch sweep.sbatch SPEC.toml OUT.csv}
out=${2:?usage: sbatch sweep.sbatch SPEC.toml OUT.csv}
vmc=${VMC:-$(command -v vmc || echo build/vmc)}
threads=${SLURM_CPUS_PER_TASK:-1}
resume=()
[[ "${RESUME:-0}" == 1 ]] && resume=(--resume)

# OpenMPI's mpirun reads the allocation from SLURM (no hostfile needed) and starts one rank per
# task; --bind-to none lets each rank's threads use all the cores SLURM gave its task.
# (srun --mpi=pmix works as well where SLURM was built with PMIx.)
mpirun --bind-to none -np "${SLURM_NTASKS}" \
  "$vmc" sweep "$spec" --out "$out" -j "$threads" "${resume[@]}"
