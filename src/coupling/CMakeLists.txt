add_library(qs_coupling INTERFACE)
target_link_libraries(qs_coupling INTERFACE qs_core)
