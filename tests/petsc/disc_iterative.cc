// SPDX-License-Identifier: LGPL-2.1-or-later
// disc_iterative with the PETSc back end (FGMRES with ML through PETSc).
#include "../solvers/disc_iterative.cc"
