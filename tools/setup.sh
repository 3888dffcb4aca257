#!/usr/bin/env bash
# Installs every Debian package fclass needs to build, test and run. Idempotent: quiet
# and quick when everything is already there. Needs root (or sudo) on Debian 12.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libyaml-cpp-dev libpcl-dev catch2 libcli11-dev nlohmann-json3-dev
  libembree-dev libassimp-dev libbenchmark-dev libpng-dev
  clang-14 libclang-rt-14-dev clang-format
  python3-yaml python3-jsonschema
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "fclass setup: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
