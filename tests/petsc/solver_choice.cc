// SPDX-License-Identifier: LGPL-2.1-or-later
// solver_choice with the PETSc back end (the switch from FGMRES to MUMPS).
#include "../solvers/solver_choice.cc"
