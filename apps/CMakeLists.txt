# The command-line program; each verb lives in its own cli/cmd_*.cpp.
file(GLOB TELEOMAP_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(teleomap_cli ${TELEOMAP_CLI_SOURCES})
set_target_properties(teleomap_cli PROPERTIES OUTPUT_NAME teleomap)
teleomap_target_defaults(teleomap_cli)
target_link_libraries(teleomap_cli PRIVATE teleomap::teleomap CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
