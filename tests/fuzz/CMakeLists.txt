# The fuzz target over the scene reader, the --set parser and the spheres CSV reader.
# fuzz_replay (any compiler) runs the stored corpus and every input that ever crashed, in ctest;
# with -DQS_FUZZ=ON and clang (make fuzz), fuzz_inputs is the libFuzzer binary itself.
set(_qs_fuzz_libs qs_scene qs_io)  # lbm/schemes.hpp only for the registered names (header-only)
add_executable(fuzz_replay fuzz_inputs.cpp replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE ${_qs_fuzz_libs} qs_warnings)
# found/: what a 10-minute `make fuzz` (101 342 inputs, no crash) added in coverage, merged with -merge=1.
add_test(NAME fuzz_replay COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/found
         ${CMAKE_CURRENT_SOURCE_DIR}/crashes)
qs_test_timeout(fuzz_replay 300)
if(QS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "QS_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_executable(fuzz_inputs fuzz_inputs.cpp)
  target_link_libraries(fuzz_inputs PRIVATE ${_qs_fuzz_libs})
  target_link_options(fuzz_inputs PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_inputs PRIVATE -fsanitize=fuzzer)
endif()
