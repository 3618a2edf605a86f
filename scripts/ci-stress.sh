#!/usr/bin/env bash
# CI gate of the stress harness (docs/stress.md): a seeded batch of
# 300 random fields of mixed sizes (3..20 obstacles, cycled per seed), box
# and polygon obstacles with up to 3 motion pieces, some of them up to twice
# as fast as the robot, each planned, checked exactly and replayed in Box2D.
# Fails (exit 3) on any collision, checker disagreement, invalid plan or
# checker error; infeasible fields and planner limits are reported, not
# failures. The seed is fixed, so a failure here reproduces anywhere with the
# command in out/ci-stress/failures/seed-*/command.sh.
#
#   bash scripts/ci-stress.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-out/ci-stress}
"$build/cli/stplan" stress --count 300 --seed 20240801 --obstacles 3..20 --speed-ratio 2 --pieces 3 \
  --shapes box,polygon -o "$out"
