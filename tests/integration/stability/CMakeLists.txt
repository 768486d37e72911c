# Extremes of issue 7 part 2 through the command line (quick set, < 60 s); --slow for make validate.
add_test(NAME stability_extremes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_stability.py $<TARGET_FILE:quicksand>)
qs_test_timeout(stability_extremes 300)
# A box with no fluid path: the connectivity check and its diagnostic (the guard is qs_app's).
qs_add_test(test_no_fluid_path SOURCES test_no_fluid_path.cpp LIBS qs_app)

