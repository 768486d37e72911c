qs_add_test(test_dem
  SOURCES test_psd.cpp test_contact.cpp test_neighbours.cpp test_column.cpp test_packing_scene.cpp test_spring.cpp test_placement.cpp test_force_contributions.cpp
  LIBS qs_dem qs_scene qs_io)
