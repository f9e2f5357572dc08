// SPDX-License-Identifier: LGPL-2.1-or-later
// amg_columns with the PETSc back end (the two-level PCMG of the column
// aggregation, ML through PETSc on its coarse level).
#include "../solvers/amg_columns.cc"
