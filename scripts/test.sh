#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-2.1-or-later
# Install dependencies, build in Release, and run the test suite (deal.II
# harness through CTest; tests with .mpirun=2 in their name use two ranks):
# all tests with the Trilinos back end (./build), then the linear-algebra
# tests (tests/petsc) with the PETSc back end (./build-petsc). Arguments go
# to both ctest runs (e.g. -R disc).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
scripts/build.sh Trilinos
scripts/build.sh PETSc
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
status=0
(cd build && ctest -j "$(nproc)" --output-on-failure "$@") || status=1
(cd build-petsc && ctest -j "$(nproc)" --output-on-failure "$@") || status=1
exit $status
