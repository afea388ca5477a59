#!/usr/bin/env bash
# Installs what cobuild needs from Debian 12's packages, only what is missing
# (idempotent: a second run installs nothing and does not touch the network).
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libbullet-dev libbullet-extras-dev libeigen3-dev libassimp-dev libosmesa6-dev
  libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev libpng-dev ffmpeg libglpk-dev liblemon-dev
  libxml2-utils
  python3-matplotlib python3-scipy parallel
  clang-14 libfuzzer-14-dev
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
