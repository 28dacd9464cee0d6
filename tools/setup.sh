#!/usr/bin/env bash
# One idempotent set-up for a fresh Debian 12 machine (as root): installs the Debian packages
# tlsph needs if any is missing, configures the Release build once and builds incrementally.
# When everything is already there it only runs an up-to-date `cmake --build` (a few seconds).
# Arguments, if any, are the build targets (e.g. `tlsph` for the command line alone).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="${TLSPH_BUILD_DIR:-$root/build}"

packages=(
  cmake g++ make pkg-config
  libsundials-dev libeigen3-dev libhdf5-dev libvtk9-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib python3-yaml
  # The ThreadSanitizer tree of the `tsan` tests (CMakeLists.txt): clang, LLVM's OpenMP with
  # its Archer tool, and the TSan runtime (only recommended by clang, so named here).
  clang-14 libomp-14-dev libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "tlsph setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
targets=()
for t in "$@"; do targets+=(--target "$t"); done
# Progress lines are dropped; compiler messages and the build's own status are kept.
set -o pipefail
cmake --build "$build" -j"$(nproc)" "${targets[@]}" 2>&1 |
  { grep -vE '^\[ *[0-9]+%\]|^Consolidate|^Scanning|^Built target|^gmake' || true; }
