add_library(qs_dem INTERFACE)
target_link_libraries(qs_dem INTERFACE qs_core)
