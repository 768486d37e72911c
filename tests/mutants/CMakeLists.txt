# The mutation suite (tests/mutants/mutants.toml). Scheme mutants live in quicksand_extra_scheme
# (tests/unit/lbm); each source mutant is a quicksand whose one source file is compiled from a
# copy with the planted defect: its object takes precedence over the library's at link time.
# The toml is read here with regular expressions: a source mutant's find/replace strings are
# one line each, without escaped characters. A `find` that is no longer in its file is a configure
# error, so the suite cannot silently test nothing.
set(_mutants_toml ${CMAKE_CURRENT_SOURCE_DIR}/mutants.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_mutants_toml})
file(READ ${_mutants_toml} _toml)
# ; [ ] would split or bracket CMake list elements: stand-ins while the file is cut into blocks
string(REPLACE "[[mutant]]" "@MUTANT@" _toml "${_toml}")
string(REPLACE ";" "@SEMI@" _toml "${_toml}")
string(REPLACE "[" "@LB@" _toml "${_toml}")
string(REPLACE "]" "@RB@" _toml "${_toml}")
string(REPLACE "@MUTANT@" ";" _blocks "${_toml}")
list(REMOVE_AT _blocks 0)
set(QS_SOURCE_MUTANTS "")
get_target_property(_qs_app_dir qs_app SOURCE_DIR)
foreach(b IN LISTS _blocks)
  string(REGEX MATCH "kind = \"([a-z]+)\"" _ "${b}")
  if(NOT CMAKE_MATCH_1 STREQUAL "source")
    continue()
  endif()
  foreach(k name file find replace)
    string(REGEX MATCH "\n${k} = \"([^\n]*)\"\n" _ "${b}")
    if(NOT CMAKE_MATCH_1)
      message(FATAL_ERROR "tests/mutants/mutants.toml: a source mutant without ${k}")
    endif()
    set(_v "${CMAKE_MATCH_1}")
    string(REPLACE "@SEMI@" ";" _v "${_v}")
    string(REPLACE "@LB@" "[" _v "${_v}")
    string(REPLACE "@RB@" "]" _v "${_v}")
    set(_m_${k} "${_v}")
  endforeach()
  file(READ ${PROJECT_SOURCE_DIR}/${_m_file} _src)
  string(FIND "${_src}" "${_m_find}" _at)
  string(FIND "${_src}" "${_m_find}" _at_last REVERSE)
  if(_at EQUAL -1 OR NOT _at EQUAL _at_last)
    message(FATAL_ERROR "mutant ${_m_name}: '${_m_find}' is not exactly once in ${_m_file}: update tests/mutants/mutants.toml")
  endif()
  string(REPLACE "${_m_find}" "${_m_replace}" _src "${_src}")
  get_filename_component(_fn ${_m_file} NAME)
  set(_copy ${CMAKE_CURRENT_BINARY_DIR}/${_m_name}/${_fn})
  file(WRITE ${_copy}.tmp "${_src}")
  file(COPY_FILE ${_copy}.tmp ${_copy} ONLY_IF_DIFFERENT)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${_m_file})
  add_executable(quicksand_mut_${_m_name} ${_qs_app_dir}/main.cpp ${_copy})
  # -O1: the copy of solver.cpp would take minutes at -O3; the cases it runs are small.
  target_link_libraries(quicksand_mut_${_m_name} PRIVATE qs_app CLI11::CLI11)
  target_compile_options(quicksand_mut_${_m_name} PRIVATE -O1)
  list(APPEND QS_SOURCE_MUTANTS quicksand_mut_${_m_name})
endforeach()

add_test(NAME mutation_suite
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_mutants.py --bin-dir $<TARGET_FILE_DIR:quicksand>
          --extra $<TARGET_FILE:quicksand_extra_scheme> --out ${CMAKE_CURRENT_BINARY_DIR}/out --shipped-control-elsewhere)
qs_test_timeout(mutation_suite 900)
