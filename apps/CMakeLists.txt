# The live viewer (HTTP on localhost), kept out of the library.
add_library(teleomap_viewer STATIC viewer/live_viewer.cpp)
teleomap_target_defaults(teleomap_viewer)
target_include_directories(teleomap_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
target_link_libraries(teleomap_viewer PUBLIC teleomap::teleomap PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)

# The command-line program; each verb lives in its own cli/cmd_*.cpp.
file(GLOB TELEOMAP_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(teleomap_cli ${TELEOMAP_CLI_SOURCES})
set_target_properties(teleomap_cli PROPERTIES OUTPUT_NAME teleomap)
teleomap_target_defaults(teleomap_cli)
target_link_libraries(teleomap_cli PRIVATE teleomap::teleomap teleomap_viewer CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)
# Installed as <prefix>/bin/teleomap, finding libteleomap in <prefix>/lib wherever the prefix is.
set_target_properties(teleomap_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${TELEOMAP_LIB_FROM_BINDIR}")
install(TARGETS teleomap_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
