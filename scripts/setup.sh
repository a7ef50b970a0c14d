#!/usr/bin/env bash
# Installs Kerf's Debian 12 build dependencies (only the missing ones), then configures and builds.
# Usage: scripts/setup.sh [--no-build] [--debug] [--test-tools] [--bench-tools]
#   --test-tools also installs what only the tests use: ParaView (pvbatch, python3-paraview),
#   xvfb and Mesa to check that ParaView opens Kerf's files, netCDF's ncdump for the
#   comparator's independent cross-check, numpy for the Taylor bar's post-processing, and scipy
#   for the LCM scene's Exodus reader (crushed_zone.py).
#   --bench-tools also installs what only bench/run.sh uses: matplotlib and numpy for Debian's
#   python3 (the plots), scipy (the LCM scene's Exodus reader), and netCDF's ncdump (the
#   stability test's NaN check).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Why each package is here: see README.md, "Dependencies".
packages=(
  build-essential cmake
  trilinos-all-dev libptscotch-dev libscotch-dev   # Tpetra/Teuchos/Zoltan2/NOX/Belos/Ifpack2; Scotch is linked by Trilinos' targets
  libexodusii-dev libnetcdf-dev                    # Exodus II mesh and output files
  libopenmpi-dev openmpi-bin                       # MPI
  libboost-dev                                     # Boost (header-only parts)
  libgtest-dev                                     # unit tests
  libmuparser-dev                                  # expressions of x, y, z, t in BCs
  libnanoflann-dev                                 # k-d tree neighbor search
  libeigen3-dev                                    # small dense linear algebra (3x3, 6x6 solves)
)

build_type=Release
do_build=1
for a in "$@"; do
  case "$a" in
    --no-build) do_build=0 ;;
    --debug) build_type=Debug ;;
    --test-tools) packages+=(paraview python3-paraview xvfb xauth libgl1-mesa-dri netcdf-bin python3 python3-numpy python3-scipy) ;;
    --bench-tools) packages+=(python3 python3-matplotlib python3-numpy python3-scipy netcdf-bin) ;;
    *) echo "setup: unknown option $a" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ $do_build -eq 1 ] || exit 0

cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=$build_type
cmake --build "$here/build" -j "$(nproc)"
