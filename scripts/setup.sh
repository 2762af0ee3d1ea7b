#!/usr/bin/env bash
# Installs everything dustagg needs on a fresh Debian machine that has only the
# compiler, CMake, GoogleTest and Google Benchmark. Idempotent: packages that are
# already present are skipped, so the second run costs a second.
set -euo pipefail

deb_packages=(
  libeigen3-dev        # 3x3 symmetric eigenproblems (metrics, rigid bodies)
  libcli11-dev         # command line
  libtomlplusplus-dev  # configuration files
  nlohmann-json3-dev   # JSON output and metadata
  libfmt-dev           # formatting
  python3-numpy        # readers, validation scripts (/usr/bin/python3)
)

missing=()
for p in "${deb_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
echo "setup: dependencies present"
