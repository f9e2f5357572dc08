#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-2.1-or-later
# Install dependencies, build in Release, and run the main job:
#   scripts/setup-and-run.sh [FILE.prm] [number of MPI ranks]
# With no argument: prm/disc.prm (the paper's 3 kV circular-electrode case) on one rank.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
scripts/build.sh
prm="${1:-prm/disc.prm}"
ranks="${2:-1}"
if [ "$ranks" -gt 1 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  exec mpirun -np "$ranks" --oversubscribe build/buckle "$prm"
fi
exec build/buckle "$prm"
