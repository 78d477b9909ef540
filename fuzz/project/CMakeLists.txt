# A small separate project: the libFuzzer targets, compiled with clang (-fsanitize=fuzzer,address,
# undefined) from only the library sources they need (core, kinematics, human, io, the table
# loader and the datagram decoder), so that the
# fuzz run in CI costs one small build, not a second build of everything.
cmake_minimum_required(VERSION 3.22)
project(teleomap_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()
get_filename_component(ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(fmt REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
file(GLOB SOURCES CONFIGURE_DEPENDS
  "${ROOT}/src/teleomap/core/*.cpp" "${ROOT}/src/teleomap/kinematics/*.cpp"
  "${ROOT}/src/teleomap/human/*.cpp" "${ROOT}/src/teleomap/io/*.cpp")
set(SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -g -O1)
add_library(teleomap_fuzzlib STATIC ${SOURCES})
target_include_directories(teleomap_fuzzlib PUBLIC "${ROOT}/include")
target_compile_definitions(teleomap_fuzzlib PRIVATE TELEOMAP_DEFAULT_DATA_DIR="${ROOT}/data")
target_compile_options(teleomap_fuzzlib PRIVATE ${SAN} -fsanitize=fuzzer-no-link)
target_link_libraries(teleomap_fuzzlib PUBLIC Eigen3::Eigen urdfdom::urdfdom_model fmt::fmt assimp::assimp yaml-cpp)  # core/yaml_text.cpp
# The loaders of the configuration files and the datagram decoder (issue 15): only the sources
# they need, so that NLopt, KDL and the rest stay out of the fuzz build.
add_library(teleomap_fuzzlib_config STATIC "${ROOT}/src/teleomap/mapping/mapping_table.cpp"
  "${ROOT}/src/teleomap/mapping/habitual_workspace.cpp" "${ROOT}/src/teleomap/mapping/robot_profile.cpp"
  "${ROOT}/src/teleomap/mapping/gripper.cpp"
  "${ROOT}/src/teleomap/sim/scene_yaml.cpp" "${ROOT}/src/teleomap/sim/scene.cpp" "${ROOT}/src/teleomap/sim/mesh.cpp"
  "${ROOT}/src/teleomap/runtime/protocol.cpp" "${ROOT}/src/teleomap/runtime/robot_protocol.cpp"
  "${ROOT}/src/teleomap/runtime/suit_streams.cpp"
  "${ROOT}/src/teleomap/runtime/suit_xsens.cpp" "${ROOT}/src/teleomap/runtime/suit_noitom.cpp" "${ROOT}/src/teleomap/runtime/rtde.cpp"
  "${ROOT}/src/teleomap/runtime/suit_tcp.cpp" "${ROOT}/src/teleomap/runtime/udp.cpp")
target_compile_options(teleomap_fuzzlib_config PRIVATE ${SAN} -fsanitize=fuzzer-no-link)
target_link_libraries(teleomap_fuzzlib_config PUBLIC teleomap_fuzzlib yaml-cpp)
# The scenario, safety-settings and rig loaders (fuzz_config): the safety layer, the cycle's
# settings parser and the scenario reader, which check what they load against it.
file(GLOB SAFETY_SOURCES CONFIGURE_DEPENDS "${ROOT}/src/teleomap/safety/*.cpp")
add_library(teleomap_fuzzlib_safety STATIC ${SAFETY_SOURCES} "${ROOT}/src/teleomap/cycle/safety_settings.cpp"
  "${ROOT}/src/teleomap/sim/proximity.cpp" "${ROOT}/src/teleomap/sim/scene_index.cpp" "${ROOT}/src/teleomap/sim/scenario.cpp")
target_compile_options(teleomap_fuzzlib_safety PRIVATE ${SAN} -fsanitize=fuzzer-no-link)
target_link_libraries(teleomap_fuzzlib_safety PUBLIC teleomap_fuzzlib_config)
foreach(name fuzz_motion_csv fuzz_bvh fuzz_urdf fuzz_table fuzz_yaml fuzz_datagram fuzz_robot_datagram
    fuzz_xsens fuzz_noitom_binary fuzz_noitom_ascii fuzz_config fuzz_rtde fuzz_tcp_framing)
  add_executable(${name} "${ROOT}/fuzz/${name}.cpp")
  target_compile_options(${name} PRIVATE ${SAN} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=address,undefined,fuzzer)
  target_link_libraries(${name} PRIVATE teleomap_fuzzlib teleomap_fuzzlib_config teleomap_fuzzlib_safety)
endforeach()
