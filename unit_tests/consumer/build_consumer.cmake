# cmake -P build_consumer.cmake: proves that a scheme written outside the
# tree runs through the installed driver from a deck.
#   1. installs the (already built) Nami build tree into a fresh prefix,
#   2. configures and builds unit_tests/consumer/project (a library that
#      registers the scheme "Relaxed Jacobi") against that prefix,
#   3. runs the installed `nami` on the project's still-tank deck under
#      mpiexec, once with that scheme (loaded by Run/Scheme Libraries) and
#      once with ISPH,
#   4. compares the two runs' pressure sensors (compare_with_isph.py).
# Nothing here builds Nami itself: cmake --install fails if the build is stale
# or incomplete, and so does this script.
#
# Variables (-D): NAMI_BINARY_DIR, CONSUMER_SOURCE_DIR, WORK_DIR, GENERATOR,
# CXX_COMPILER, BUILD_TYPE, MPIEXEC, MPIEXEC_NUMPROC_FLAG, MPIEXEC_FLAGS
# (space separated), NP, PYTHON, TOLERANCE (of p/(rho g H), see
# compare_with_isph.py).
foreach(var NAMI_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER MPIEXEC NP PYTHON TOLERANCE)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "build_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT MPIEXEC_NUMPROC_FLAG)
  set(MPIEXEC_NUMPROC_FLAG -np)
endif()
separate_arguments(mpi_flags UNIX_COMMAND "${MPIEXEC_FLAGS}")

set(prefix ${WORK_DIR}/install)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(step name)
  string(TIMESTAMP start "%s")
  message(STATUS "[consumer] ${name}: ${ARGN}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  string(TIMESTAMP stop "%s")
  math(EXPR seconds "${stop} - ${start}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "[consumer] ${name} failed (exit ${rc}) after ${seconds} s")
  endif()
  message(STATUS "[consumer] ${name} done in ${seconds} s")
endfunction()

step(install ${CMAKE_COMMAND} --install ${NAMI_BINARY_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/lib/cmake/Nami/NamiConfig.cmake AND NOT EXISTS ${prefix}/lib64/cmake/Nami/NamiConfig.cmake)
  file(GLOB_RECURSE configs ${prefix}/*/NamiConfig.cmake)
  if(NOT configs)
    message(FATAL_ERROR "[consumer] no NamiConfig.cmake under ${prefix}")
  endif()
endif()

set(build_type_arg)
if(BUILD_TYPE)
  set(build_type_arg -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
endif()
# The package registry is off so that only the fresh prefix can provide Nami.
step(configure ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${build} -G ${GENERATOR}
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${build_type_arg}
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)

# The consumer must have found the installed package, not some other Nami.
file(STRINGS ${build}/CMakeCache.txt nami_dir REGEX "^Nami_DIR:")
string(REGEX REPLACE "^Nami_DIR:[A-Z]+=" "" nami_dir "${nami_dir}")
file(REAL_PATH "${nami_dir}" nami_dir)
file(REAL_PATH "${prefix}" real_prefix)
string(FIND "${nami_dir}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "[consumer] Nami_DIR is '${nami_dir}', not inside the install prefix ${real_prefix}")
endif()
message(STATUS "[consumer] found Nami at ${nami_dir}")

step(build ${CMAKE_COMMAND} --build ${build})
set(library ${build}/libnami_relaxed_jacobi.so)
if(NOT EXISTS ${library})
  message(FATAL_ERROR "[consumer] the build made no ${library}")
endif()
set(nami ${prefix}/bin/nami)
set(deck ${CONSUMER_SOURCE_DIR}/hydrostatic_tank.xml)
step(run-relaxed-jacobi ${MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} ${NP} ${mpi_flags} ${nami} ${deck}
  "--set=Run/Scheme Libraries={${library}}" "--set=Scheme/Name=Relaxed Jacobi"
  "--set=Output/Directory=${WORK_DIR}/relaxed_jacobi")
step(run-isph ${MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} ${NP} ${mpi_flags} ${nami} ${deck}
  "--set=Scheme/Name=ISPH" "--set=Output/Directory=${WORK_DIR}/isph")
step(compare ${PYTHON} ${CONSUMER_SOURCE_DIR}/compare_with_isph.py ${WORK_DIR}/relaxed_jacobi ${WORK_DIR}/isph
  ${TOLERANCE})
