# cmake -P build_consumer.cmake: proves that a project outside the tree can
# find_package(Nami) from an install and link against it.
#   1. installs the (already built) Nami build tree into a fresh prefix,
#   2. configures and builds unit_tests/consumer/project against that prefix,
#   3. runs the consumer's executable under mpiexec.
# Nothing here builds Nami itself: cmake --install fails if the build is stale
# or incomplete, and so does this script.
#
# Variables (-D): NAMI_BINARY_DIR, CONSUMER_SOURCE_DIR, WORK_DIR, GENERATOR,
# CXX_COMPILER, BUILD_TYPE, MPIEXEC, MPIEXEC_NUMPROC_FLAG, MPIEXEC_FLAGS
# (space separated), NP.
foreach(var NAMI_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER MPIEXEC NP)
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
step(run ${MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} ${NP} ${mpi_flags} ${build}/my_scheme)
