#!/usr/bin/env bash
# Installs, with apt-get, the Debian 12 packages the build needs that are missing.
set -euo pipefail
# The Python module needs pybind11, the Python headers and NumPy; pip, setuptools and venv
# are for `pip install --no-build-isolation .`.
packages=(g++ make cmake ccache libcgal-dev libeigen3-dev libboost-dev libboost-graph-dev
          libgmp-dev libmpfr-dev libspectra-dev libtbb-dev
          pybind11-dev python3-dev python3-numpy python3-pip python3-setuptools python3-venv "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
