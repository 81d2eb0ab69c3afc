#!/usr/bin/env bash
# Installs the built Hooke into a fresh prefix, then configures, builds and runs
# examples/library against the installed package (find_package(Hooke), Hooke::hooke).
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d /tmp/hooke-install-XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/Hooke/HookeConfig.cmake"
test -x "$work/prefix/bin/hooke"
cmake -S "$source/examples/library" -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/example" > "$work/build.log"
cd "$work" && "$work/example/hanging_chain"
# The installed executable finds its installed default scene.
"$work/prefix/bin/hooke" --set "Time Integration/Number of Steps=2" --output-dir "$work/run" \
  | grep -q "hooke: 2 steps"
