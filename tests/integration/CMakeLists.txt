# Whole scenes through the command line.
add_test(NAME quick_condition_small COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_quick.py $<TARGET_FILE:quicksand>)
set_tests_properties(quick_condition_small PROPERTIES TIMEOUT 900)
add_subdirectory(stability)
