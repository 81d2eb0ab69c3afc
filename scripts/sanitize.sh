#!/usr/bin/env bash
# Builds the unit and numerics tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (HOOKE_SANITIZE, clang, serial Kokkos as Debian's is) in their own folder and runs them; any
# sanitizer report fails its test (options in tests/CMakeLists.txt, docs/reliability.md).
# Environment: HOOKE_SANITIZE_BUILD_DIR (default ./build-sanitize).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${HOOKE_SANITIZE_BUILD_DIR:-$here/build-sanitize}
"$here/scripts/install-deps.sh"
# -O1 and no NDEBUG: asserts stay on and the instrumented build compiles faster than -O3.
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DHOOKE_SANITIZE=ON \
  -DHOOKE_PYTHON=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1
# Only what the sanitized tests run.
cmake --build "$build" -j "$(nproc)" --target hooke_unit_tests test_numerics

if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
cd "$build" && exec ctest -j "$(nproc)" --output-on-failure -R '^(unit|test_numerics\.np[12])$' "$@"
