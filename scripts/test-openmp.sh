#!/usr/bin/env bash
# Hooke under Kokkos OpenMP threads: builds the OpenMP Trilinos when its prefix does not hold it
# yet (scripts/build-trilinos-openmp.sh, about 35 min on a fresh 2-core machine, then cached),
# builds Hooke on it, checks that the binary really runs threads, and runs the numerics,
# reference and hard tests: those of one rank with OMP_NUM_THREADS threads, those of several
# ranks with one thread a rank (2 cores). CI runs it (.ci/run).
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

# One test at a time, and no more threads than cores: a test of one rank takes the threads, a
# test of several ranks one thread a rank. Oversubscribed, every kernel's barrier and every MPI
# wait costs a scheduler time slice: a 2-rank test (PinnedNodes.NeverMoveToTheBit) took 431 s
# with two threads a rank on two cores, against 1.6 s with Debian's Serial Trilinos.
cd "$build"
labels='numerics|regression|hard'
# The tests' names by the processors they take (ctest's PROCESSORS property), as regexes.
tests_taking() {
  ctest --show-only=json-v1 -L "$labels" | python3 -c '
import json
import sys

wanted = sys.argv[1]
names = []
for test in json.load(sys.stdin)["tests"]:
    processors = 1
    for prop in test.get("properties", []):
        if prop["name"] == "PROCESSORS":
            processors = prop["value"]
    if (processors == 1) == (wanted == "one"):
        names.append(test["name"].replace(".", "[.]"))
print("^(" + "|".join(names) + ")$")
' "$1"
}
status=0
OMP_NUM_THREADS=$threads ctest -j 1 -R "$(tests_taking one)" --output-on-failure "$@" || status=1
# Unbound: bound, each rank's one thread would take the first place, the same core for all.
OMP_NUM_THREADS=1 OMP_PROC_BIND=false OMP_PLACES='' \
  ctest -j 1 -R "$(tests_taking several)" --output-on-failure "$@" || status=1
exit $status
