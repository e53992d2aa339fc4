#!/usr/bin/env bash
# Installs every Debian 12 package MGR needs to build, test and fetch its sample data.
# Used by the README and by .ci/run; safe to run again.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build
  libglfw3-dev libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libglm-dev
  libyaml-cpp-dev libvalijson-dev nlohmann-json3-dev
  libopenimageio-dev openimageio-tools
  libinsighttoolkit5-dev zlib1g-dev libexpat1-dev libdcmtk-dev
  libopenmesh-dev libtinygltf-dev
  doctest-dev libcli11-dev libimgui-dev
  glslang-tools xvfb xauth
  ffmpeg elastix
  clang libclang-rt-14-dev
  python3 python3-numpy
  ca-certificates
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing ${missing[*]}; run as root (apt-get install needs it)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${missing[@]}"
