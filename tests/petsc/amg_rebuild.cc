// amg_rebuild with the PETSc back end (ML through PCML, rebuilt every step).
#include "../amg_rebuild.cc"
