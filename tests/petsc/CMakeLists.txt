# The tests of a build with -DBUCKLE_LINEAR_ALGEBRA=PETSc: those tests of the
# parent directory that exercise the linear algebra, each compiled from the
# parent's source (NAME.cc here includes ../NAME.cc) and compared against the
# PETSc back end's own NAME.output here.
deal_ii_pickup_tests()
