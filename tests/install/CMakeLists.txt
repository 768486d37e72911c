# `cmake --install` of this build into a scratch prefix, then a project outside the tree that
# finds it with find_package(quicksand), builds against the installed headers and runs. The
# consumer gets this build's flags: libraries built with sanitizers need them at its link.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DGENERATOR=${CMAKE_GENERATOR}
          -DCXX=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
qs_test_timeout(install_consumer 600)
