find_package(benchmark REQUIRED)
add_executable(imphoton_bench ray_throughput_bench.cpp)
target_link_libraries(imphoton_bench PRIVATE imphoton_io benchmark::benchmark imphoton_warnings)
target_compile_definitions(imphoton_bench PRIVATE IMPHOTON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
