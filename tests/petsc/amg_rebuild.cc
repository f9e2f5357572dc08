// SPDX-License-Identifier: LGPL-2.1-or-later
// amg_rebuild with the PETSc back end (ML through PCML, rebuilt every step).
#include "../solvers/amg_rebuild.cc"
