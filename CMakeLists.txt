cmake_minimum_required(VERSION 3.22)
project(quicksand VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The static libraries are linked into the Python module too, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(QS_NATIVE "tune Release builds for this machine's CPU (-march=native); OFF: a portable build" ON)
option(QS_PYTHON "build the Python module (needs Debian's pybind11-dev)" ON)
# Schemes kept outside src/ (a scheme under development, the test-only ones): one header each,
# a ;-list; the binary, the Python module and the unit tests are built with them
# (docs/adding-a-boundary-scheme.md; make try-scheme FILE=...).
set(QS_EXTRA_SCHEMES "" CACHE STRING "headers of extra LBM schemes to register (a ;-list of paths)")
include(${PROJECT_SOURCE_DIR}/cmake/extra_schemes.cmake)
include(CTest)  # BUILD_TESTING (ON by default): the tests, and GoogleTest only then
include(GNUInstallDirs)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# Warnings and optimization are set per target through these interface libraries, never globally.
add_library(qs_warnings INTERFACE)
target_compile_options(qs_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
add_library(qs_opt INTERFACE)
target_compile_options(qs_opt INTERFACE $<$<CONFIG:Release>:-O3 -funroll-loops>
  $<$<AND:$<CONFIG:Release>,$<BOOL:${QS_NATIVE}>>:-march=native>)

# The version, the commit and the flags that matter, for `quicksand --version` and result.json:
# regenerated on every build (the commit moves without a re-configure), rewritten only on change.
set(QS_BUILD_INFO_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(qs_build_info_gen ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${QS_BUILD_INFO_DIR}/qs_build_info.hpp
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DNATIVE=${QS_NATIVE}
          -DCOMPILER=${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${QS_BUILD_INFO_DIR}/qs_build_info.hpp
  COMMENT "build info")
add_library(qs_build_info INTERFACE)
target_include_directories(qs_build_info INTERFACE $<BUILD_INTERFACE:${QS_BUILD_INFO_DIR}>)
add_dependencies(qs_build_info qs_build_info_gen)

add_subdirectory(src)
if(QS_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# ---- install: libraries, public headers, the binary, and a package config for find_package
set(QS_LIBRARIES qs_core qs_io qs_lbm qs_geometry qs_dem qs_scene qs_coupling)
if(TARGET qs_app)
  list(APPEND QS_LIBRARIES qs_app)
endif()
foreach(t ${QS_LIBRARIES})
  string(REPLACE "qs_" "" _name ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${_name})
  add_library(quicksand::${_name} ALIAS ${t})
endforeach()
set_target_properties(qs_warnings PROPERTIES EXPORT_NAME warnings)
set_target_properties(qs_opt PROPERTIES EXPORT_NAME opt)
set_target_properties(qs_build_info PROPERTIES EXPORT_NAME build_info)
set(QS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/quicksand)
install(TARGETS ${QS_LIBRARIES} qs_warnings qs_opt qs_build_info EXPORT quicksandTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quicksand)
install(TARGETS quicksand RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quicksand FILES_MATCHING PATTERN "*.hpp")
install(EXPORT quicksandTargets NAMESPACE quicksand:: DESTINATION ${QS_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/quicksandConfig.cmake.in ${CMAKE_BINARY_DIR}/quicksandConfig.cmake
  INSTALL_DESTINATION ${QS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/quicksandConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/quicksandConfig.cmake ${CMAKE_BINARY_DIR}/quicksandConfigVersion.cmake
  DESTINATION ${QS_CMAKE_DIR})
