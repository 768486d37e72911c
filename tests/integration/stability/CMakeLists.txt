# Extremes of issue 7 part 2 through the command line (quick set, < 60 s); --slow for make validate.
add_test(NAME stability_extremes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_stability.py $<TARGET_FILE:quicksand>)
set_tests_properties(stability_extremes PROPERTIES TIMEOUT 300)
