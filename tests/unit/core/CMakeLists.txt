qs_add_test(test_core SOURCES test_units.cpp LIBS qs_core)
