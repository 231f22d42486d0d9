#!/usr/bin/env bash
# Installs every build, test and plotting dependency of rodbed from Debian 12 packages.
# Idempotent; run as root (or with sudo). Nothing is downloaded at configure or build time.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libhdf5-dev hdf5-tools libhypre-dev libopenmpi-dev openmpi-bin
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib python3-h5py python3-pandas python3-vtk9 xvfb xauth
)
missing=()
for p in "${packages[@]}"; do
  # ParaView's python3-paraview also provides the vtk module and conflicts with python3-vtk9.
  if [ "$p" = python3-vtk9 ] && /usr/bin/python3 -c 'import vtk' 2>/dev/null; then continue; fi
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${missing[*]}"
