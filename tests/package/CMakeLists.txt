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
