# The Python module `teleomap` (pybind11 from Debian), built next to the library: importable from
# the build tree with PYTHONPATH=<build>/python, installed with the package.
# Debian's interpreter, for which python3-numpy, python3-pytest and pybind11-dev are packaged (a
# pyenv or venv python3 earlier on PATH has none of them); override with -DPython_EXECUTABLE=.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)
set(TELEOMAP_PYTHON "${Python_EXECUTABLE}" CACHE INTERNAL "the interpreter of the Python module")

# NO_EXTRAS: no link-time optimisation (it would triple the link time on 2 cores).
# One source per stage (module_<stage>.cpp, shared helpers in module_common.hpp); teleomap_module.cpp
# defines the module and binds them in order.
pybind11_add_module(teleomap_python MODULE NO_EXTRAS teleomap_module.cpp module_kinematics.cpp module_io.cpp
  module_mapping.cpp module_safety.cpp module_sim.cpp module_runtime.cpp)
set_target_properties(teleomap_python PROPERTIES OUTPUT_NAME teleomap
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
teleomap_target_defaults(teleomap_python)
target_link_libraries(teleomap_python PRIVATE teleomap::teleomap)
# Type stubs generated from the built module itself (signatures and docstrings), so they follow it.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/teleomap.pyi
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
          ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py ${CMAKE_BINARY_DIR}/python
  DEPENDS teleomap_python ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py
  COMMENT "Type stubs build/python/teleomap.pyi" VERBATIM)
add_custom_target(teleomap_python_stubs ALL DEPENDS ${CMAKE_BINARY_DIR}/python/teleomap.pyi)

# Installed where Debian's python3 looks for a prefix's modules (<prefix>/lib/python3.11/
# dist-packages is on sys.path for /usr/local), finding libteleomap in <prefix>/lib.
set(TELEOMAP_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the Python module is installed, relative to the prefix")
file(RELATIVE_PATH lib_from_python "/p/${TELEOMAP_PYTHON_INSTALL_DIR}" "/p/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(teleomap_python PROPERTIES INSTALL_RPATH "$ORIGIN/${lib_from_python}")
install(TARGETS teleomap_python LIBRARY DESTINATION ${TELEOMAP_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES ${CMAKE_BINARY_DIR}/python/teleomap.pyi DESTINATION ${TELEOMAP_PYTHON_INSTALL_DIR}
  COMPONENT python)

if(TELEOMAP_BUILD_TESTS)
  add_test(NAME python_pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  # RUN_SERIAL: one test drives `teleomap serve` in real time (as the e2e tests do).
  set_tests_properties(python_pytest PROPERTIES TIMEOUT 600 LABELS python RUN_SERIAL TRUE
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TELEOMAP_DATA_DIR=${TELEOMAP_DATA_DIR};TELEOMAP_CLI=$<TARGET_FILE:teleomap_cli>")
endif()
