qs_add_test(test_coupling
  SOURCES test_bulk_band.cpp
  LIBS qs_coupling)
