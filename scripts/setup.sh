#!/usr/bin/env bash
# Installs the Debian packages cdsp needs (when any is missing), then
# configures and builds cdsp in Release into build/ (or $CDSP_BUILD_DIR).
#
#   scripts/setup.sh            install what is missing, configure, build
#   scripts/setup.sh --tests    the same, with what the tests need beyond the
#                               build: headless Chromium for tests/browser
#   scripts/setup.sh --deps [PACKAGE...]
#                               install what is missing only (and PACKAGEs)
#
# Idempotent: when every package is present it makes no apt call, and the
# build step is an incremental rebuild.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libceres-dev libeigen3-dev libsuitesparse-dev libgoogle-glog-dev
  libgflags-dev libopenmesh-dev libgtest-dev libgmock-dev libbenchmark-dev
  libopenblas-dev libmetis-dev libosmesa6-dev libpng-dev nlohmann-json3-dev
  libcgal-dev libcgal-demo pybind11-dev python3-dev python3-numpy python3-pytest
  libjs-three libcpp-httplib-dev
)
# The browser tests drive Chromium: only the tests need it.
test_packages=(chromium chromium-driver python3-selenium)

if [[ "${1:-}" == "--deps" ]]; then packages+=("${@:2}"); fi
if [[ "${1:-}" == "--tests" ]]; then packages+=("${test_packages[@]}"); fi

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${CDSP_BUILD_DIR:-"$root_dir/build"}

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "cdsp setup: installing ${missing[*]}"
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[[ "${1:-}" == "--deps" ]] && exit 0

cmake -S "$root_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "$(nproc)"
