#!/usr/bin/env bash
# Installs every build and test dependency of ballast from Debian 12 packages.
# Idempotent: when everything is already installed it only checks and returns.
set -euo pipefail

# libcairo2-dev draws the figures (ballast::plot); fonts-dejavu-core is the face its text is set in:
# fontconfig would pull some font in anyway, this one is what the tests were made with.
# libopenmpi-dev and openmpi-bin are MPI (ballast::parallel's processes, `mpirun` for its tests);
# libvtk9-dev pulls them in too, but they are ours to list.
# pybind11-dev, python3-dev, python3-numpy and python3-pytest build and test the Python module
# (docs/python.md) for Debian's /usr/bin/python3; matplotlib stays optional (the examples skip plots).
packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
  libboost-graph-dev
  libvtk9-dev
  libopenmpi-dev openmpi-bin
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev zlib1g-dev
  libcairo2-dev fonts-dejavu-core
  pybind11-dev python3-dev python3-numpy python3-pytest
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
