#!/usr/bin/env bash
# Configure and build buckle in Release mode in ./build.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build --target buckle -j "$(nproc)"
