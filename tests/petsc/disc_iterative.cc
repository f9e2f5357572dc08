// disc_iterative with the PETSc back end (FGMRES with ML through PETSc).
#include "../disc_iterative.cc"
