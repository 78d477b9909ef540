# A program of someone else's, built against an installed teleomap with find_package only
# (tests/package/run_package_test.cmake configures it with CMAKE_PREFIX_PATH=<prefix>).
cmake_minimum_required(VERSION 3.22)
project(teleomap_consumer LANGUAGES CXX)

find_package(teleomap 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE teleomap::teleomap)
