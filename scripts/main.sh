#!/usr/bin/env bash
# The main job on its embedded default. Until the error-versus-time report lands (issue 7), it
# builds and runs the worked example, which prints the Möller–Trumbore solve step by step from
# the kernel's own intermediates.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh main
cmake -S . -B build/main -G Ninja -DCMAKE_BUILD_TYPE=Release -DRTRI_BUILD_TESTS=OFF >/dev/null
cmake --build build/main --target worked_example >/dev/null
build/main/examples/worked_example
