add_executable(quicksand main.cpp deposition.cpp run_flow.cpp run_packing.cpp run_quick.cpp guards.cpp)
target_link_libraries(quicksand PRIVATE qs_scene qs_io qs_lbm qs_geometry qs_dem qs_coupling
  CLI11::CLI11 OpenMP::OpenMP_CXX qs_warnings qs_opt)
target_compile_definitions(quicksand PRIVATE QS_VERSION="${PROJECT_VERSION}")
