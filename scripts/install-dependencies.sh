#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-2.1-or-later
# Install what buckle needs from Debian 12's own packages, if missing.
set -euo pipefail
# libopenblas0-serial: an optimised BLAS (Debian's own) for the direct solver, ~3x faster
# factorisations than the reference BLAS libdeal.ii-dev pulls in.
# python3-matplotlib: the picture scripts in postprocess/ (and their test).
packages=(libdeal.ii-dev numdiff cmake g++ make libopenblas0-serial python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" > /dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
