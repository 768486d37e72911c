# A clone needs nothing beside itself: no tracked file names a folder outside the repository.
add_test(NAME standalone_paths COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_standalone.py ${PROJECT_SOURCE_DIR})
