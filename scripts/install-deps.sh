#!/usr/bin/env bash
# Installs the Debian 12 packages stplan builds, tests and renders with.
# Idempotent: only missing packages are fetched. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbox2d-dev libeigen3-dev libosmesa6-dev
  coinor-libclp-dev coinor-libcbc-dev
  nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfreetype-dev fonts-dejavu-core libpng-dev
  python3 python3-jsonschema
  ffmpeg
  # the Python package (python/): Debian's Python 3.11, pybind11, NumPy; pytest,
  # matplotlib and PIL for its tests and example; pip, venv for `pip install ./python`
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib python3-pil
  python3-pip python3-setuptools python3-wheel python3-venv
)

[ -n "${STPLAN_SKIP_SLURM:-}" ] || bash "$(dirname "$0")/slurm/install-deps.sh"  # slurm-wlm, munge, jq: the Slurm test

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
