include(GoogleTest)
find_package(GTest REQUIRED)

# Test helpers shared by all test programs (KDL oracle, allocation counter, random configurations).
add_library(teleomap_test_support STATIC support/kdl_oracle.cpp support/alloc_counter.cpp support/test_main.cpp
  support/paths.cpp support/processes.cpp support/loop_fixtures.cpp support/fcl_oracle.cpp support/ur_emulator.cpp)
teleomap_target_defaults(teleomap_test_support)
target_include_directories(teleomap_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The libraries some tests use directly (the shared libteleomap links them privately).
target_link_libraries(teleomap_test_support PUBLIC teleomap::teleomap teleomap_urdf_kdl GTest::gtest
  fmt::fmt nlohmann_json::nlohmann_json assimp::assimp fcl)
# The only absolute paths compiled into the tests (support/paths.cpp support/processes.cpp).
set_source_files_properties(support/paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "TELEOMAP_TEST_DATA_DIR=\"${TELEOMAP_DATA_DIR}\";TELEOMAP_CLI_PATH=\"$<TARGET_FILE:teleomap_cli>\"")

# One test program per pipeline stage folder: tests/<stage>/*.cpp.
# e2e and runtime: loops running at real time over loopback (they count commands per second); their
# tests run alone, so that a loaded machine does not starve them.
foreach(stage core kinematics human metrics mapping safety cycle sim io runtime cli e2e)
  file(GLOB stage_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp")
  if(stage_sources)
    set(serial "")
    if(stage STREQUAL "e2e" OR stage STREQUAL "runtime")
      set(serial SERIAL)
    endif()
    teleomap_add_test(test_${stage} SOURCES ${stage_sources} LIBS teleomap_test_support ${serial})
    add_dependencies(test_${stage} teleomap_cli 01_stream_recording 02_alarm_receiver 03_xsens_sender 04_noitom_sender)
  endif()
endforeach()
add_subdirectory(architecture)  # the stage order of include/ and src/ (docs/architecture.md)
add_subdirectory(browser)
add_subdirectory(package)  # install, find_package(teleomap) from a consumer, the installed CLI
