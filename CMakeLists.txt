cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})

# The linear algebra back end: Trilinos (Amesos, ML) or PETSc (MUMPS, GAMG).
set(BUCKLE_LINEAR_ALGEBRA "Trilinos" CACHE STRING "Linear algebra back end: Trilinos or PETSc")
set_property(CACHE BUCKLE_LINEAR_ALGEBRA PROPERTY STRINGS Trilinos PETSc)
if(NOT BUCKLE_LINEAR_ALGEBRA MATCHES "^(Trilinos|PETSc)$")
  message(FATAL_ERROR "BUCKLE_LINEAR_ALGEBRA must be Trilinos or PETSc, not '${BUCKLE_LINEAR_ALGEBRA}'.")
endif()
string(TOUPPER "${BUCKLE_LINEAR_ALGEBRA}" _back_end)
if(NOT DEAL_II_WITH_${_back_end} OR NOT DEAL_II_WITH_P4EST OR NOT DEAL_II_WITH_MPI)
  message(FATAL_ERROR "buckle needs deal.II with MPI, p4est and ${BUCKLE_LINEAR_ALGEBRA} (Debian's libdeal.ii-dev has them).")
endif()
message(STATUS "buckle: linear algebra back end ${BUCKLE_LINEAR_ALGEBRA}")

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()
deal_ii_initialize_cached_variables()
project(buckle CXX)

string(TOLOWER "${BUCKLE_LINEAR_ALGEBRA}" BACK_END)
set(BUCKLE_SOURCES
  source/parameters.cc
  source/atomic_file.cc
  source/material.cc
  source/electrode_loads.cc
  source/scene.cc
  source/load_parameter.cc
  source/assembler.cc
  source/problem.cc
  source/profile_fit.cc
  source/linear_solver.cc
  source/petsc_matrix_copy.cc
  source/linear_solver_${BACK_END}.cc
  source/elasticity_system.cc
  source/axisymmetric_system.cc
  source/axisymmetric_model.cc
  source/axisymmetric_branch.cc
  source/fourier_stability.cc
  source/level.cc
  source/newton_solver.cc
  source/load_path.cc
  source/deflation_norm.cc
  source/deflation_sweep.cc
  source/sweep_checkpoint.cc
  source/parameter_continuation.cc
  source/solution_measures.cc
  source/solution_set.cc
  source/solution_recorder.cc
  source/solution_search.cc
  source/spectrum.cc
  source/stability.cc
  source/branch_follower.cc
  source/load_parameter_branch.cc
  source/elasticity_branch.cc
  source/voltage_series.cc
  source/symmetry_images.cc
  source/output_writer.cc
  source/run_summary.cc
  source/driver.cc
  mesh_generators/grading.cc
  mesh_generators/polar_sheet.cc
  )
if(BUCKLE_LINEAR_ALGEBRA STREQUAL "PETSc")
  list(APPEND BUCKLE_SOURCES source/linear_solver_petsc_columns.cc)
endif()
# The scenes register themselves (static Scene::Registration objects): a new
# scene is a new file in scenes/. The library is shared so that every scene's
# registration runs, referenced or not.
file(GLOB BUCKLE_SCENES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/*.cc)
list(APPEND BUCKLE_SOURCES ${BUCKLE_SCENES})

add_library(buckle_lib SHARED ${BUCKLE_SOURCES})
target_include_directories(buckle_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
if(BUCKLE_LINEAR_ALGEBRA STREQUAL "PETSc")
  target_compile_definitions(buckle_lib PUBLIC BUCKLE_USE_PETSC)
endif()
deal_ii_setup_target(buckle_lib)

add_executable(buckle source/main.cc)
deal_ii_setup_target(buckle)
target_link_libraries(buckle buckle_lib)

enable_testing()
add_subdirectory(tests)
