#!/usr/bin/env bash
# Installs the Debian packages whetstone builds with, when any is missing (needs root or
# sudo). Safe to run repeatedly: it does nothing when everything is there.
set -euo pipefail
packages=(cmake g++ ninja-build pkg-config libeigen3-dev nlohmann-json3-dev
          libtinyobjloader-dev doctest-dev libcli11-dev libtbb-dev libstb-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install_deps: installing ${missing[*]}" >&2
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
