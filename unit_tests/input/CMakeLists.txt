nami_add_unit_test(input_validation SOURCES InputValidationTest.cpp DEPENDS Nami::input RANKS 1)
