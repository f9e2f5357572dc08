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
# The components, one folder a subsystem (doc/architecture.md): every .cc below
# source/ but main.cc and the linear algebra back end not chosen. The scenes and
# models register themselves (static Registration objects): a new scene is a
# new file in scenes/, a new model a new folder. The library is shared so that
# every registration runs, referenced or not.
file(GLOB_RECURSE BUCKLE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*/*.cc
  ${CMAKE_SOURCE_DIR}/scenes/*.cc
  ${CMAKE_SOURCE_DIR}/mesh_generators/*.cc)
list(FILTER BUCKLE_SOURCES EXCLUDE REGEX "/linear_solver_(petsc|trilinos|petsc_columns)\\.cc$")
list(APPEND BUCKLE_SOURCES source/solvers/linear_solver_${BACK_END}.cc)
if(BUCKLE_LINEAR_ALGEBRA STREQUAL "PETSc")
  list(APPEND BUCKLE_SOURCES source/solvers/linear_solver_petsc_columns.cc)
endif()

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
