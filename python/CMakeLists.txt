# The Python module: `import quicksand` (python/quicksand/__init__.py) over the pybind11
# extension _quicksand (module.cpp), which links the drivers (src/app, qs_app). Built into
# ${CMAKE_BINARY_DIR}/python/quicksand, so PYTHONPATH=build/python imports it from the build
# tree; installed into QS_PYTHON_INSTALL_DIR/quicksand. Skipped, with a message, without
# Python's headers or pybind11 (Debian: python3-dev, pybind11-dev).

# Debian's interpreter (its numpy, its pybind11) unless one is given: a python3 first on PATH
# may be another one.
if(NOT DEFINED Python_EXECUTABLE)
  if(DEFINED PYTHON_EXECUTABLE)
    set(Python_EXECUTABLE ${PYTHON_EXECUTABLE})
  elseif(EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
endif()
if(Python_EXECUTABLE)
  set(Python_EXECUTABLE ${Python_EXECUTABLE} CACHE FILEPATH "the Python the module is built for")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
if(NOT Python_FOUND)
  message(STATUS "quicksand Python module: skipped (no Python ${Python_EXECUTABLE} with its headers: apt install python3-dev)")
  return()
endif()
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(STATUS "quicksand Python module: skipped (no pybind11: apt install pybind11-dev)")
  return()
endif()
message(STATUS "quicksand Python module: for ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")

set(QS_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE PATH
  "where `make install` puts the quicksand package (relative: under CMAKE_INSTALL_PREFIX; Debian's layout)")
set(QS_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/quicksand)

pybind11_add_module(_quicksand NO_EXTRAS module.cpp)
target_link_libraries(_quicksand PRIVATE qs_app qs_warnings)
set_target_properties(_quicksand PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${QS_PYTHON_PACKAGE_DIR})
# The pure-Python half next to it (configure_file re-copies it whenever it changes).
configure_file(quicksand/__init__.py ${QS_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)

install(TARGETS _quicksand LIBRARY DESTINATION ${QS_PYTHON_INSTALL_DIR}/quicksand)
install(FILES quicksand/__init__.py DESTINATION ${QS_PYTHON_INSTALL_DIR}/quicksand)
