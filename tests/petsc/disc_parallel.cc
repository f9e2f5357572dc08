// SPDX-License-Identifier: LGPL-2.1-or-later
// disc_parallel with the PETSc back end (MUMPS): np = 1 and np = 2 agree.
#include "../solvers/disc_parallel.cc"
