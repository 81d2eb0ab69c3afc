#!/usr/bin/env bash
# Installs Hooke's build and run dependencies from Debian 12's own packages, and the Python lint
# (Ruff's WebAssembly build, from npm's registry: Debian 12 has no ruff) into scripts/ruff.
# Idempotent: when everything is installed it only checks and returns (well under a second).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  trilinos-all-dev         # Trilinos 13.2: Teuchos, Kokkos, KokkosKernels, Tpetra, Belos, Ifpack2, Amesos2, NOX, Thyra, Stratimikos, MueLu
  libptscotch-dev          # Zoltan2's Scotch header (Distribution/Partition = Graph); also the scotch .so links Tacho names
  libopenmpi-dev openmpi-bin
  libgtest-dev             # unit tests
  python3 python3-numpy    # test drivers that compare output files; eigenvalues in hard cases
  python3-vtk9             # the test that reads the ParaView output back with VTK's reader
  python3-matplotlib       # scripts/render_gallery.py and the benchmarks' plots
  time                     # /usr/bin/time: the benchmarks' peak memory (bench/partition.py, bench/performance.py)
  python3-dev pybind11-dev # the Python module (import hooke)
  python3-mpi4py           # the Python module on several ranks (optional for it, used by its tests)
  clang libclang-rt-14-dev # scripts/sanitize.sh and scripts/fuzz.sh: ASan, UBSan, libFuzzer
  clang-format             # CI's format check (.clang-format)
)

# Node runs the Python lint (scripts/ruff/lint.js); any node of 18 or later will do.
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then packages+=(nodejs npm); fi

# Ruff, pinned by scripts/ruff/package-lock.json.
install_ruff() {
  local here
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
  if [ ! -d "$here/ruff/node_modules/@astral-sh/ruff-wasm-nodejs" ]; then
    echo "install-deps: installing Ruff into scripts/ruff"
    npm ci --prefix "$here/ruff" --no-audit --no-fund --loglevel=error
  fi
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  install_ruff
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q "${missing[@]}"
install_ruff
