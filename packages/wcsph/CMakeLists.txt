nami_add_package(wcsph
  SOURCES WcsphScheme.cpp WcsphRegistration.cpp
  DEPENDS Nami::schemes)
