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
  # One folder a subsystem, as in source/ (doc/architecture.md): every
  # subfolder with a CMakeLists.txt but petsc/ (a new folder is picked up).
  file(GLOB _folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(_folder ${_folders})
    if(NOT _folder STREQUAL "petsc" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_folder}/CMakeLists.txt)
      add_subdirectory(${_folder})
    endif()
  endforeach()
  # The picture scripts (postprocess/) on a real run, with Debian's Python
  # and matplotlib (scripts/install-dependencies.sh installs them).
  find_program(BUCKLE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(BUCKLE_PYTHON3)
    add_test(NAME postprocess_pictures
      COMMAND ${BUCKLE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/postprocess_pictures.py
        $<TARGET_FILE:buckle> ${CMAKE_CURRENT_BINARY_DIR}/postprocess_pictures)
  endif()
endif()
