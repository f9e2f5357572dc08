// disc_iterative with the PETSc back end (FGMRES with GAMG).
#include "../disc_iterative.cc"
