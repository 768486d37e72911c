qs_add_test(test_coupling
  SOURCES test_bulk_band.cpp test_fixed_bed_porosity.cpp
  LIBS qs_coupling)
