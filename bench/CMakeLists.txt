# minder-bench: Google Benchmark microbenchmarks of each perception stage (one executable).
# Built only when the root CMakeLists found `benchmark` (Debian libbenchmark-dev).
file(GLOB minder_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(minder-bench ${minder_bench_sources})
target_link_libraries(minder-bench PRIVATE minder::eval benchmark::benchmark benchmark::benchmark_main)
minder_warnings(minder-bench)
