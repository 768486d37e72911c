add_library(qs_core units.cpp progress.cpp interrupt.cpp)
target_include_directories(qs_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/quicksand>)
target_link_libraries(qs_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE qs_warnings qs_opt)
