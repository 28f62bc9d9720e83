# consumer_find_package: installs this build tree into a fresh prefix, builds
# an out-of-tree project (project/) that does find_package(Nami) and
# registers a scheme, and runs that scheme through the installed driver from
# a deck, against ISPH. Runs against what `cmake --build` already produced;
# it rebuilds nothing.
find_program(NAMI_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
string(REPLACE ";" " " _nami_consumer_mpi_flags "${NAMI_MPIEXEC_FLAGS}")
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DNAMI_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DMPIEXEC=${MPIEXEC_EXECUTABLE}
    -DMPIEXEC_NUMPROC_FLAG=${MPIEXEC_NUMPROC_FLAG}
    "-DMPIEXEC_FLAGS=${_nami_consumer_mpi_flags}"
    -DNP=2
    -DPYTHON=${NAMI_SYSTEM_PYTHON}
    -DTOLERANCE=0.02  # of rho g H: the still tank's acceptance bound on the bottom pressure (verification/acceptance)
    -P ${CMAKE_CURRENT_SOURCE_DIR}/build_consumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES
  LABELS consumer TIMEOUT 600 PROCESSORS 2 RUN_SERIAL TRUE)
