# Compiler settings for the project's own targets (never for third-party code).
function(teleomap_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wno-sign-conversion -Werror)
  endif()
endfunction()

# A GoogleTest executable registered with CTest: teleomap_add_test(NAME SOURCES... [LIBS ...])
# SERIAL: its tests run alone (timing-sensitive end-to-end tests on a 2-core machine).
function(teleomap_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  teleomap_target_defaults(${name})
  target_link_libraries(${name} PRIVATE teleomap::teleomap GTest::gtest ${ARG_LIBS})
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "TELEOMAP_DATA_DIR=${TELEOMAP_DATA_DIR}" RUN_SERIAL ${serial})
endfunction()
