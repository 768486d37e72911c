add_library(qs_lbm INTERFACE)
target_link_libraries(qs_lbm INTERFACE qs_core)
