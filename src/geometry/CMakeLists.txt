add_library(qs_geometry INTERFACE)
target_link_libraries(qs_geometry INTERFACE qs_core)
