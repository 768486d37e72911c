add_library(qs_lbm topology.cpp solver.cpp steady.cpp)
target_link_libraries(qs_lbm PUBLIC qs_core OpenMP::OpenMP_CXX PRIVATE qs_warnings qs_opt)
