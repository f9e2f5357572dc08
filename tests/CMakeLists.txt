# deal.II test harness: NAME.cc (linked with the library) or NAME.prm (run
# with the buckle executable), compared against NAME.output by numdiff.
set(TEST_TARGET buckle)
set(TEST_LIBRARIES buckle_lib)
add_compile_definitions(
  BUCKLE_EXECUTABLE="$<TARGET_FILE:buckle>"
  BUCKLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
if(BUCKLE_LINEAR_ALGEBRA STREQUAL "PETSc")
  # A PETSc build runs only the tests of the linear algebra, from petsc/.
  add_subdirectory(petsc)
else()
  deal_ii_pickup_tests()
endif()
