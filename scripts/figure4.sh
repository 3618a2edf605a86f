#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs the main job: the Figure 4
# reproduction of Shih, Lee & Gruver (1990) into out/figure4.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc 2>/dev/null || echo 2)" --target stplan
./build/cli/stplan figure4 -o out/figure4
