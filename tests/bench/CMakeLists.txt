find_package(benchmark REQUIRED)
add_executable(imphoton_bench ray_throughput_bench.cpp)
target_link_libraries(imphoton_bench PRIVATE imphoton_scenefile imphoton_io benchmark::benchmark imphoton_warnings)
target_compile_definitions(imphoton_bench PRIVATE IMPHOTON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Map structures (hash grid, kd-tree, Embree BVH) on the photon methods' queries; nanoflann
# (libnanoflann-dev, header only) is used by this benchmark alone.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
add_executable(imphoton_map_bench map_query_bench.cpp)
target_include_directories(imphoton_map_bench PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_link_libraries(imphoton_map_bench PRIVATE imphoton_scenefile imphoton_io embree benchmark::benchmark_main
                      imphoton_warnings)
target_compile_definitions(imphoton_map_bench PRIVATE IMPHOTON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
