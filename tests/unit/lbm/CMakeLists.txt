qs_add_test(test_lbm SOURCES test_poiseuille.cpp test_conservation.cpp test_mrt.cpp test_regularized.cpp
                               test_float_shift.cpp test_kernel.cpp test_steady.cpp test_memory.cpp LIBS qs_lbm)
# Issue 7 stability extremes at the lattice level (one-node throat).
qs_add_test(test_lbm_extremes SOURCES test_throat.cpp LIBS qs_lbm)

# A quicksand with one test-only scheme defined in one file (extra_scheme/test_bounce_back.hpp),
# registered through lbm/schemes.hpp's QS_EXTRA_SCHEMES hook and no edit to any list. Only the
# sources that read the registry (solver.cpp, which instantiates the kernels, and the app, which
# prints and checks the names) are compiled again with the hook; their object files take
# precedence over qs_lbm's solver.cpp.o at link time. The app's sources and libraries are read
# from the qs_app and quicksand targets, so this stays in step with src/app/CMakeLists.txt.
get_target_property(_qs_app_src qs_app SOURCES)
get_target_property(_qs_app_dir qs_app SOURCE_DIR)
get_target_property(_qs_app_libs qs_app LINK_LIBRARIES)
get_target_property(_qs_main_libs quicksand LINK_LIBRARIES)
list(TRANSFORM _qs_app_src PREPEND ${_qs_app_dir}/)
list(REMOVE_ITEM _qs_main_libs qs_app)
add_executable(quicksand_extra_scheme ${_qs_app_src} ${_qs_app_dir}/main.cpp ${PROJECT_SOURCE_DIR}/src/lbm/solver.cpp)
target_link_libraries(quicksand_extra_scheme PRIVATE ${_qs_app_libs} ${_qs_main_libs})
target_compile_definitions(quicksand_extra_scheme PRIVATE
  QS_EXTRA_SCHEMES="${CMAKE_CURRENT_SOURCE_DIR}/extra_scheme/test_bounce_back.hpp")
add_test(NAME lbm_extra_scheme_registry
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/extra_scheme/check_extra_scheme.py
          $<TARGET_FILE:quicksand_extra_scheme> $<TARGET_FILE:quicksand>)
qs_test_timeout(lbm_extra_scheme_registry 300)
