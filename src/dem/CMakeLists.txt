# The discrete element core. Includes core/ only (never lbm/).
add_library(qs_dem grains.cpp psd.cpp placement.cpp neighbours.cpp simulation.cpp stress.cpp packing.cpp)
target_link_libraries(qs_dem PUBLIC qs_core OpenMP::OpenMP_CXX PRIVATE qs_warnings qs_opt)
