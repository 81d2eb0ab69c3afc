#!/usr/bin/env bash
# Hooke under Kokkos OpenMP threads: builds the OpenMP Trilinos when its prefix does not hold it
# yet (scripts/build-trilinos-openmp.sh, about 35 min on a fresh 2-core machine, then cached),
# builds Hooke on it, checks that the binary really runs threads, and runs the numerics,
# reference and hard tests with OMP_NUM_THREADS threads a rank. CI runs it (.ci/run).
# Environment: HOOKE_OPENMP_TRILINOS (default /opt/trilinos-openmp), HOOKE_OMP_BUILD_DIR
# (default ./build-omp), HOOKE_CMAKE_ARGS, OMP_NUM_THREADS (default 2).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
prefix=${HOOKE_OPENMP_TRILINOS:-/opt/trilinos-openmp}
build=${HOOKE_OMP_BUILD_DIR:-$here/build-omp}
threads=${OMP_NUM_THREADS:-2}

"$here/scripts/build-trilinos-openmp.sh" "$prefix"
# shellcheck disable=SC2086 # HOOKE_CMAKE_ARGS is a list of arguments
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DTrilinos_DIR="$prefix/lib/cmake/Trilinos" ${HOOKE_CMAKE_ARGS:-}
cmake --build "$build" -j "$(nproc)"

export OMP_NUM_THREADS=$threads OMP_PROC_BIND=spread OMP_PLACES=threads
# Open MPI binds each rank to one core by default: the rank's threads would then take turns on
# that core, and a race between them would rarely show.
export OMPI_MCA_hwloc_base_binding_policy=none
if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

# A suite that ran on one thread would pass without testing anything this script is for.
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/bin/hooke" "$here/examples/01-hanging-chain.xml" --output-dir "$out" > /dev/null
python3 - "$out/summary.json" "$threads" <<'EOF'
import json
import sys

summary = json.load(open(sys.argv[1]))
space, threads = summary["execution_space"], summary["threads"]
print(f"test-openmp: hooke runs on {space} with {threads} threads a rank")
if space != "OpenMP" or threads != int(sys.argv[2]):
    sys.exit(f"test-openmp: expected OpenMP with {sys.argv[2]} threads")
EOF

# One test at a time: each takes the machine's cores with its threads (2-rank tests
# oversubscribe them, as they do on one thread).
cd "$build"
exec ctest -j 1 -L 'numerics|regression|hard' --output-on-failure "$@"
