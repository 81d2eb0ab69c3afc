#!/usr/bin/env bash
# From a fresh Debian 12 machine to a result in one command:
#   bash scripts/setup.sh run [hooke arguments]   installs, builds, runs hooke (default scene)
#   bash scripts/setup.sh test                    installs, builds, runs the whole test suite
#   bash scripts/setup.sh bench NAME [arguments]  installs, builds, runs bench/NAME.py (e.g.
#                                                 accuracy, performance), which rewrites docs/
# Environment: HOOKE_BUILD_DIR (default ./build), HOOKE_CMAKE_ARGS (extra CMake arguments, e.g.
# -DTrilinos_DIR=/opt/trilinos-openmp/lib/cmake/Trilinos for another Trilinos),
# HOOKE_OPENMP_TRILINOS (default /opt/trilinos-openmp: `bench performance` also builds Hooke on
# it into BUILD-omp, for the OpenMP rows, when it exists).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-run}
[ $# -gt 0 ] && shift

"$here/scripts/install-deps.sh"
build=${HOOKE_BUILD_DIR:-$here/build}
# shellcheck disable=SC2086 # HOOKE_CMAKE_ARGS is a list of arguments
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${HOOKE_CMAKE_ARGS:-}
cmake --build "$build" -j "$(nproc)"

# Open MPI refuses to start as root (containers, CI) unless told it may.
if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

case "$mode" in
  run) exec "$build/bin/hooke" "$@" ;;
  test) cd "$build" && exec ctest -j "$(nproc)" --output-on-failure "$@" ;;
  bench)
    name=${1:?usage: $0 bench accuracy|performance|effects|robustness|default_scene}
    shift
    # Debian's interpreter, which has the packages install-deps.sh installed.
    python=/usr/bin/python3
    [ -x "$python" ] || python=python3
    case "$name" in
      performance)
        # The OpenMP rows need Hooke built on an OpenMP Trilinos
        # (scripts/build-trilinos-openmp.sh); without one the study runs without them.
        omp_trilinos=${HOOKE_OPENMP_TRILINOS:-/opt/trilinos-openmp}/lib/cmake/Trilinos
        omp=()
        if [ -d "$omp_trilinos" ]; then
          cmake -S "$here" -B "$build-omp" -G Ninja -DCMAKE_BUILD_TYPE=Release \
            -DTrilinos_DIR="$omp_trilinos"
          cmake --build "$build-omp" -j "$(nproc)"
          omp=(--omp-build "$build-omp")
        fi
        exec "$python" "$here/bench/$name.py" --build "$build" "${omp[@]}" "$@" ;;
      *) exec "$python" "$here/bench/$name.py" --hooke "$build/bin/hooke" "$@" ;;
    esac
    ;;
  *) echo "usage: $0 run|test|bench [arguments]" >&2; exit 2 ;;
esac
