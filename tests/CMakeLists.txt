include(GoogleTest)
# qs_add_test(name SOURCES ... LIBS ...): one gtest binary, registered with ctest.
function(qs_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main qs_warnings qs_opt)
  target_compile_definitions(${name} PRIVATE QS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             QS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()
foreach(d core io lbm geometry dem scene coupling)
  add_subdirectory(unit/${d})
endforeach()
add_subdirectory(integration)
