#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (HOOKE_FUZZ: clang, ASan + UBSan) and runs each for
# FUZZ_SECONDS (default 60) from its seed corpus tests/fuzz/corpus/<target>/ (left as it is: new
# inputs go to a scratch folder). Prints each target's executions and time; fails on any crash,
# broken promise (abort), sanitizer report, leak, timeout or out-of-memory, and keeps the input
# that caused it in <build>/fuzz-artifacts/.
# Environment: HOOKE_FUZZ_BUILD_DIR (default ./build-fuzz), FUZZ_SECONDS, FUZZ_TARGETS (default:
# vertex spring mass velocity target anchor beam scene scene_yaml).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${HOOKE_FUZZ_BUILD_DIR:-$here/build-fuzz}
seconds=${FUZZ_SECONDS:-60}
targets=${FUZZ_TARGETS:-vertex spring mass velocity target anchor beam scene scene_yaml}

"$here/scripts/install-deps.sh"
# -O1 and no NDEBUG, as in scripts/sanitize.sh (the two may share a build folder).
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DHOOKE_FUZZ=ON \
  -DHOOKE_PYTHON=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1
cmake --build "$build" -j "$(nproc)" --target fuzz_targets

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
status=0
for target in $targets; do
  mkdir -p "$scratch/$target"
  log="$scratch/$target.log"
  start=$(date +%s)
  result=ok
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: libFuzzer's default, stated.
  "$build/fuzz/fuzz_$target" "$scratch/$target" "$here/tests/fuzz/corpus/$target" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/$target-" >"$log" 2>&1 || result=FAILED
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  added=$(sed -n 's/^stat::new_units_added: *//p' "$log")
  echo "fuzz $target: $result, ${executions:-?} executions in $(($(date +%s) - start)) s" \
    "(${added:-?} new inputs)"
  if [ "$result" != ok ]; then
    tail -n 60 "$log"
    status=1
  fi
done
exit $status
