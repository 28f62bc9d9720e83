# nami_add_unit_test(<name> SOURCES ... DEPENDS ... [RANKS 1 2 3] [LABELS ...])
# Builds one test program (Teuchos unit-test harness, MPI-aware) and registers
# it once per rank count as <name>_np<N>, so the MPI size is part of the name.
set(NAMI_MPIEXEC_FLAGS --allow-run-as-root --oversubscribe CACHE STRING "Extra mpiexec flags for tests")

function(nami_add_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;RANKS;LABELS" ${ARGN})
  if(NOT ARG_RANKS)
    set(ARG_RANKS 1)
  endif()
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/unit_tests/UnitTestMain.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} nami_trilinos)
  target_compile_definitions(${name} PRIVATE NAMI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/unit_tests)
  nami_set_warnings(${name})
  foreach(np IN LISTS ARG_RANKS)
    add_test(NAME ${name}_np${np}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${NAMI_MPIEXEC_FLAGS}
              $<TARGET_FILE:${name}> --teuchos-suppress-startup-banner)
    set_tests_properties(${name}_np${np} PROPERTIES PROCESSORS ${np} LABELS "unit;${ARG_LABELS}" TIMEOUT 600)
  endforeach()
endfunction()
