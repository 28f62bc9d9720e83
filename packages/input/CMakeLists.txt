nami_add_package(input
  SOURCES ParameterSpec.cpp PointValidator.cpp ValueText.cpp InputValidation.cpp DefaultsWriter.cpp
  DEPENDS nami_trilinos)
