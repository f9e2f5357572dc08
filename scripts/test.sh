#!/usr/bin/env bash
# Install dependencies, build in Release, and run the test suite (deal.II
# harness through CTest; tests with .mpirun=2 in their name use two ranks).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
cd build
ctest -j "$(nproc)" --output-on-failure "$@"
