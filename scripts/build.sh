#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-2.1-or-later
# Configure and build buckle in Release mode:
#   scripts/build.sh            Trilinos back end, in ./build
#   scripts/build.sh PETSc      PETSc back end, in ./build-petsc
set -euo pipefail
cd "$(dirname "$0")/.."
back_end="${1:-Trilinos}"
case "$back_end" in
  Trilinos) dir=build ;;
  PETSc) dir=build-petsc ;;
  *) echo "usage: scripts/build.sh [Trilinos|PETSc]" >&2; exit 1 ;;
esac
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DBUCKLE_LINEAR_ALGEBRA="$back_end" \
  > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
cmake --build "$dir" --target buckle -j "$(nproc)"
