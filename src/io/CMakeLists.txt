add_library(qs_io json_out.cpp spheres_csv.cpp vtk.cpp)
target_link_libraries(qs_io PUBLIC qs_core nlohmann_json::nlohmann_json PRIVATE qs_warnings qs_opt)
