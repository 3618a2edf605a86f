#!/usr/bin/env bash
# Installs the Debian 12 packages of the Slurm test (tests/slurm/): slurm-wlm
# and munge for a single-node Slurm, jq for its checks. Idempotent. The
# packages' own services are not started (a policy-rc.d for the install):
# the test starts its daemons itself, with its own configuration.
set -euo pipefail

packages=(slurm-wlm munge jq)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -gt 0 ] || exit 0
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
policy=/usr/sbin/policy-rc.d
added_policy=0
if [ ! -e "$policy" ]; then
  printf '#!/bin/sh\nexit 101\n' | $SUDO tee "$policy" >/dev/null
  $SUDO chmod +x "$policy"
  added_policy=1
fi
trap '[ "$added_policy" -eq 0 ] || $SUDO rm -f "$policy"' EXIT
echo "install-deps: installing ${missing[*]} (Slurm test)"
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
