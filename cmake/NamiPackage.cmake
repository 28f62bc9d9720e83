# nami_add_package(<name> SOURCES ... DEPENDS ...)
# One library per package folder; public headers are the folder's *.hpp, and
# they are included as "<package>/<Header>.hpp" (e.g. "core/Kernel.hpp").

# Installed binaries find Nami's libraries relative to themselves, so that an
# install tree works under any prefix (cmake --install --prefix ...): libraries
# through $ORIGIN, executables in bin/ through $ORIGIN/../lib.
file(RELATIVE_PATH _nami_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN" "$ORIGIN/${_nami_bin_to_lib}")

function(nami_add_package name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  set(target nami_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(Nami::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME nami_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/packages>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/nami>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
  nami_set_warnings(${target})
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nami/${name})
  install(TARGETS ${target} EXPORT NamiTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

function(nami_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(NAMI_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
