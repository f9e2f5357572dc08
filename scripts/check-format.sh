#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-2.1-or-later
# Check that every C++ file follows .clang-format (Debian 12's clang-format 14):
#   scripts/check-format.sh          report the files that differ, exit 1 if any
#   scripts/check-format.sh --fix    reformat them in place
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cc' '*.h')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
clang-format --dry-run -Werror "${files[@]}"
echo "format: ${#files[@]} files follow .clang-format"
