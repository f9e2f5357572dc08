#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-2.1-or-later
# Regenerate doc/parameters.md from the program's own declarations
# (needs a build: scripts/build.sh). The test parameter_doc fails when the
# file is stale.
set -euo pipefail
cd "$(dirname "$0")/.."
build/buckle --print-parameters markdown > doc/parameters.md
echo "wrote doc/parameters.md"
