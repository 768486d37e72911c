qs_add_test(test_geometry
  SOURCES test_surface.cpp
  LIBS qs_geometry)
