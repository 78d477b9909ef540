# The installed package: install into a temporary prefix, build tests/package/consumer against it
# with find_package(teleomap), run it and the installed CLI outside the source tree.
add_test(NAME package_install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DPYTHON=$<$<BOOL:${TELEOMAP_BUILD_PYTHON}>:${TELEOMAP_PYTHON}>"
    -DPYTHON_DIR=${TELEOMAP_PYTHON_INSTALL_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_package_test.cmake)
set_tests_properties(package_install_consumer PROPERTIES TIMEOUT 600 LABELS package)

# `pip install --no-build-isolation --no-index` of the checkout into a fresh venv (pyproject.toml,
# setup.py; CMake builds in <checkout>/build-pip, beside build/), the Python examples from it, and
# `pip uninstall`: one fixture, so that only the examples' real-time part runs alone.
if(TELEOMAP_BUILD_PYTHON)
  set(pip_test ${TELEOMAP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pip_install_test.py)
  set(pip_venv --venv ${CMAKE_CURRENT_BINARY_DIR}/pip-venv)
  add_test(NAME python_pip_install COMMAND ${pip_test} install ${pip_venv} --source ${PROJECT_SOURCE_DIR})
  add_test(NAME python_pip_examples COMMAND ${pip_test} examples ${pip_venv} --source ${PROJECT_SOURCE_DIR}
    --cli $<TARGET_FILE:teleomap_cli> --build-python ${CMAKE_BINARY_DIR}/python)
  add_test(NAME python_pip_uninstall COMMAND ${pip_test} uninstall ${pip_venv})
  set_tests_properties(python_pip_install PROPERTIES TIMEOUT 1500 LABELS "package;python;slow"
    FIXTURES_SETUP pip_venv)
  # The slow tier (tests/tiers): a second library build in build-pip, 2-4 min after any source
  # change on 2 cores. RUN_SERIAL: the examples drive `teleomap serve` in real time, like python_pytest.
  set_tests_properties(python_pip_examples PROPERTIES TIMEOUT 120 LABELS "package;python;slow"
    FIXTURES_REQUIRED pip_venv RUN_SERIAL TRUE)
  set_tests_properties(python_pip_uninstall PROPERTIES TIMEOUT 120 LABELS "package;python;slow"
    FIXTURES_CLEANUP pip_venv)
endif()
