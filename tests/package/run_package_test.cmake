# cmake -DBUILD_DIR=... -DCONSUMER_DIR=... -DGENERATOR=... -DCXX_COMPILER=... -P run_package_test.cmake
# Everything happens in a fresh folder under the system's temporary directory (outside the source
# tree) with TELEOMAP_DATA_DIR unset, so the data can only come from the installed prefix.
cmake_minimum_required(VERSION 3.22)

if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
  set(tmp "$ENV{TMPDIR}")
else()
  set(tmp "/tmp")
endif()
string(RANDOM LENGTH 10 tag)
set(work "${tmp}/teleomap-package-test-${tag}")
set(prefix "${work}/prefix")
file(MAKE_DIRECTORY "${work}")
message(STATUS "package test in ${work}")
set(noenv ${CMAKE_COMMAND} -E env --unset=TELEOMAP_DATA_DIR)

function(run what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${work}" RESULT_VARIABLE rc
    OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

function(expect_file path)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endfunction()

# 1. Install.
run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f bin/teleomap include/teleomap/core/data_paths.hpp include/teleomap/mapping/clip_runner.hpp
          share/teleomap/data/robots/lingxi5.urdf share/teleomap/data/report/index.html
          share/teleomap/data/scenarios/kite_table.yaml)
  expect_file("${prefix}/${f}")
endforeach()
file(GLOB config "${prefix}/lib*/cmake/teleomap/teleomapConfig.cmake")
file(GLOB version "${prefix}/lib*/cmake/teleomap/teleomapConfigVersion.cmake")
if(NOT config OR NOT version)
  message(FATAL_ERROR "no teleomapConfig.cmake / teleomapConfigVersion.cmake under ${prefix}/lib*")
endif()

# 2. A consumer project, configured and built against the prefix with find_package(teleomap 0.1).
run("consumer configure" ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${work}/consumer-build"
  -G "${GENERATOR}" -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_PREFIX_PATH=${prefix})
run("consumer build" ${CMAKE_COMMAND} --build "${work}/consumer-build")

# 3. It runs, maps a built-in motion, and the library found the installed data folder.
run("consumer" ${noenv} "${work}/consumer-build/consumer")
message(STATUS "consumer:\n${run_output}")
file(REAL_PATH "${prefix}/share/teleomap/data" data_dir)
string(FIND "${run_output}" "data ${data_dir}\n" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the consumer's library did not use the installed data ${data_dir}")
endif()
if(NOT run_output MATCHES "\nok\n")
  message(FATAL_ERROR "the consumer's results are implausible")
endif()

# 3b. The installed Python module imports from the prefix and finds the same data.
if(PYTHON)
  expect_file("${prefix}/${PYTHON_DIR}/teleomap.pyi")
  run("python import" ${noenv} PYTHONPATH=${prefix}/${PYTHON_DIR} ${PYTHON}
    ${CMAKE_CURRENT_LIST_DIR}/check_module.py)
  message(STATUS "python:\n${run_output}")
  string(FIND "${run_output}" "data ${data_dir}\n" at)
  string(FIND "${run_output}" "module ${prefix}/${PYTHON_DIR}/teleomap" at_module)
  if(at EQUAL -1 OR at_module EQUAL -1)
    message(FATAL_ERROR "the installed Python module did not load from the prefix with its data")
  endif()
endif()

# 4. The installed CLI's main job, from outside the source tree.
run("teleomap demo" ${noenv} "${prefix}/bin/teleomap" demo --out "${work}/demo")
expect_file("${work}/demo/index.html")
expect_file("${work}/demo/data.js")
string(REGEX MATCH "[0-9]+ scenarios in [0-9.]+ s" summary "${run_output}")
message(STATUS "installed teleomap demo: ${summary}")

# 5. The CLI resolves built-in names in the installed data (a robot only the prefix has), also
#    after the prefix is moved.
file(COPY_FILE "${prefix}/share/teleomap/data/robots/lingxi5.urdf"
     "${prefix}/share/teleomap/data/robots/package_test_arm.urdf")
run("teleomap fk (installed)" ${noenv} "${prefix}/bin/teleomap" fk package_test_arm)
file(RENAME "${prefix}" "${work}/moved")
run("teleomap fk (moved prefix)" ${noenv} "${work}/moved/bin/teleomap" fk package_test_arm)

file(REMOVE_RECURSE "${work}")
message(STATUS "package test passed")
