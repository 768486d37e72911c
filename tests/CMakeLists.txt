include(GoogleTest)
# Sanitized builds run 5-20x slower: make test-sanitize sets the scale, which multiplies every
# test's time limit and reaches the scripts (their subprocess limits) as QS_TIMEOUT_SCALE.
set(QS_TEST_TIMEOUT_SCALE 1 CACHE STRING "multiplies every test's time limit (sanitizer builds)")
# qs_test_timeout(name seconds): the test's limit, scaled; the scale passed on to its scripts.
function(qs_test_timeout name seconds)
  math(EXPR t "${seconds} * ${QS_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${t}
                       ENVIRONMENT_MODIFICATION "QS_TIMEOUT_SCALE=set:${QS_TEST_TIMEOUT_SCALE}")
endfunction()
math(EXPR _qs_gtest_timeout "900 * ${QS_TEST_TIMEOUT_SCALE}")
# qs_add_test(name SOURCES ... LIBS ...): one gtest binary, registered with ctest.
function(qs_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main qs_warnings qs_opt)
  target_compile_definitions(${name} PRIVATE QS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             QS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${_qs_gtest_timeout})
endfunction()
foreach(d core io lbm geometry dem scene coupling)
  add_subdirectory(unit/${d})
endforeach()
add_subdirectory(integration)
add_subdirectory(install)
add_subdirectory(standalone)
add_subdirectory(fuzz)
add_subdirectory(mutants)
