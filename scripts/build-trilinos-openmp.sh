#!/usr/bin/env bash
# Builds the Trilinos 13.2 subset Hooke uses, from Debian's own source package, with Kokkos OpenMP as
# the default execution space, and installs it into PREFIX (default /opt/trilinos-openmp).
#
#   scripts/build-trilinos-openmp.sh [PREFIX]
#   cmake -S . -B build-omp -DTrilinos_DIR=PREFIX/lib/cmake/Trilinos   # Hooke, unchanged
#
# Why from source: Debian's trilinos-all-dev has Kokkos Serial only. Why these options: see
# ../shared/notes/trilinos-openmp.md (one-shot configure so NOX's Tpetra stack is not cached OFF;
# Thyra enabled as a whole so MueLu registers with Stratimikos; Epetra and Galeri off; only the types
# Hooke instantiates; Scotch, as Debian's build has it, for Distribution/Partition = Graph).
# Measured on 2 cores: ~35 min wall for the build on an idle machine (42 min beside other
# builds), 153 MB installed.
# Scratch space (source 0.8 GB, build 0.5 GB) goes to WORK_DIR (default /var/tmp/hooke-trilinos).
# Cached: a PREFIX that already holds the build of this very script (its digest is stamped into
# PREFIX/share/hooke-trilinos-openmp.sha256) is left as it is, and the script returns at once.
set -euo pipefail

prefix=${1:-/opt/trilinos-openmp}
work=${WORK_DIR:-/var/tmp/hooke-trilinos}
jobs=${JOBS:-$(nproc)}
here=$(cd "$(dirname "$0")" && pwd)

stamp="$prefix/share/hooke-trilinos-openmp.sha256"
digest=$(sha256sum "$here/$(basename "$0")" | cut -d' ' -f1)
if [ -f "$prefix/lib/cmake/Trilinos/TrilinosConfig.cmake" ] && [ -f "$stamp" ] &&
  [ "$(cat "$stamp")" = "$digest" ]; then
  echo "build-trilinos-openmp: $prefix already holds this build"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi

# Build tools and the libraries Trilinos links; Hooke's own dependencies (MPI, GTest, …) come from
# install-deps.sh so both Trilinos paths need the same machine set-up.
"$here/install-deps.sh"
need=(dpkg-dev cmake ninja-build g++ libopenmpi-dev openmpi-bin libblas-dev liblapack-dev
      libptscotch-dev)
missing=()
for p in "${need[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}"
fi

mkdir -p "$work"
cd "$work"
start=$(date +%s)

# A private deb-src list and package index, so the machine's apt configuration is left untouched.
if [ ! -d src ]; then
  mkdir -p apt/sources.list.d apt/lists/partial
  cat >apt/sources.list.d/debian-src.sources <<'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  apt_opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$work/apt/sources.list.d"
            -o "Dir::State::Lists=$work/apt/lists")
  apt-get "${apt_opts[@]}" update -q
  apt-get "${apt_opts[@]}" source --download-only trilinos
  dsc=$(ls trilinos_13.2.0-*.dsc | head -n 1)
  dpkg-source -x "$dsc" src.partial
  mv src.partial src
fi

cmake -G Ninja -S src -B build \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_C_COMPILER=mpicc -DCMAKE_CXX_COMPILER=mpicxx \
  -DBUILD_SHARED_LIBS=ON \
  -DTrilinos_ENABLE_Fortran=OFF \
  -DTrilinos_ENABLE_ALL_PACKAGES=OFF \
  -DTrilinos_ENABLE_ALL_OPTIONAL_PACKAGES=OFF \
  -DTrilinos_ENABLE_TESTS=OFF -DTrilinos_ENABLE_EXAMPLES=OFF \
  -DTrilinos_ENABLE_EXPLICIT_INSTANTIATION=ON \
  -DTrilinos_ENABLE_DEVELOPMENT_MODE=OFF \
  -DTrilinos_ENABLE_OpenMP=ON \
  -DTPL_ENABLE_MPI=ON \
  -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=ON \
  -DTrilinos_ENABLE_COMPLEX=OFF -DTrilinos_ENABLE_FLOAT=OFF \
  -DTrilinos_ENABLE_Teuchos=ON -DTrilinos_ENABLE_Kokkos=ON -DTrilinos_ENABLE_KokkosKernels=ON \
  -DTrilinos_ENABLE_Tpetra=ON -DTrilinos_ENABLE_Belos=ON -DTrilinos_ENABLE_Ifpack2=ON \
  -DTrilinos_ENABLE_Amesos2=ON -DTrilinos_ENABLE_NOX=ON \
  -DTrilinos_ENABLE_Thyra=ON -DTrilinos_ENABLE_ThyraTpetraAdapters=ON \
  -DTrilinos_ENABLE_Epetra=OFF -DTrilinos_ENABLE_Galeri=OFF \
  -DTrilinos_ENABLE_Stratimikos=ON \
  -DTrilinos_ENABLE_MueLu=ON -DTrilinos_ENABLE_Zoltan2=ON \
  -DTPL_ENABLE_Scotch=ON -DScotch_INCLUDE_DIRS=/usr/include/scotch \
  -DNOX_ENABLE_KOKKOS_SOLVER_STACK=ON \
  -DTpetra_INST_OPENMP=ON -DTpetra_INST_SERIAL=OFF \
  -DTpetra_INST_DOUBLE=ON -DTpetra_INST_FLOAT=OFF -DTpetra_INST_LONG_DOUBLE=OFF \
  -DTpetra_INST_COMPLEX_DOUBLE=OFF -DTpetra_INST_COMPLEX_FLOAT=OFF \
  -DTpetra_INST_INT_INT=OFF -DTpetra_INST_INT_LONG=OFF -DTpetra_INST_INT_LONG_LONG=ON \
  -DTpetra_INST_INT_UNSIGNED=OFF -DTpetra_INST_INT_UNSIGNED_LONG=OFF \
  -DKokkosKernels_INST_EXECSPACE_SERIAL=OFF \
  -DKokkosKernels_INST_OFFSET_INT=OFF

ninja -C build -j "$jobs"
$sudo ninja -C build install
$sudo mkdir -p "$(dirname "$stamp")"
echo "$digest" | $sudo tee "$stamp" > /dev/null

echo "build-trilinos-openmp: installed into $prefix in $(( ($(date +%s) - start) / 60 )) min"
echo "  build Hooke with: cmake -S . -B build-omp -DTrilinos_DIR=$prefix/lib/cmake/Trilinos"
echo "  run with:         OMP_NUM_THREADS=2 OMP_PROC_BIND=spread OMP_PLACES=threads mpirun --bind-to none -np 1 ..."
