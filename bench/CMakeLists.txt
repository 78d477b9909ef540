find_package(benchmark REQUIRED)
# Benchmarks compare teleomap with a peer on the same work in the same run; bench_main prints the
# ratios. One program per file bench/bench_*.cpp.
add_library(teleomap_bench_main STATIC bench_main.cpp)
teleomap_target_defaults(teleomap_bench_main)
target_link_libraries(teleomap_bench_main PUBLIC benchmark::benchmark)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
list(REMOVE_ITEM bench_sources "${CMAKE_CURRENT_SOURCE_DIR}/bench_main.cpp")
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  teleomap_target_defaults(${name})
  target_link_libraries(${name} PRIVATE teleomap::teleomap teleomap_bench_main teleomap_deps::kdl_parser
    teleomap_deps::kdl)
  target_compile_definitions(${name} PRIVATE TELEOMAP_BENCH_DATA_DIR="${TELEOMAP_DATA_DIR}")
endforeach()
