# The library: one folder per pipeline stage under src/teleomap/, headers under include/teleomap/.
# Sources are globbed so that adding a file to a stage needs no CMake edit.
file(GLOB_RECURSE TELEOMAP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/teleomap/*.cpp")
add_library(teleomap ${TELEOMAP_SOURCES})
add_library(teleomap::teleomap ALIAS teleomap)
teleomap_target_defaults(teleomap)
target_include_directories(teleomap PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
# The compiled-in data folder, on the one source that reads it (the others stay path-independent).
set_source_files_properties(teleomap/core/data_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "TELEOMAP_DEFAULT_DATA_DIR=\"${TELEOMAP_DATA_DIR}\"")
target_link_libraries(teleomap
  PUBLIC Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model fmt::fmt yaml-cpp nlohmann_json::nlohmann_json assimp::assimp
          teleomap_deps::kdl Threads::Threads PkgConfig::SODIUM NLopt::nlopt)
set_target_properties(teleomap PROPERTIES POSITION_INDEPENDENT_CODE ON)
