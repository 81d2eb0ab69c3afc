#!/usr/bin/env bash
# The lattice dropped on the ground, on two MPI ranks: each rank owns half of the nodes (in
# z-slabs), evaluates the links that touch them, and rank 0 gathers the outputs into one
# ParaView series; the answer matches the 1-rank run to solver tolerance.
#   bash examples/06-two-ranks.sh [hooke arguments]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
hooke=${HOOKE:-$here/../build/bin/hooke}
# Open MPI refuses to start as root (containers, CI) unless told it may.
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
exec mpirun -np 2 "$hooke" "$here/03-lattice-on-ground.xml" "$@"
