# Benchmark programs (timed commands, not tests): see README "Performance".
add_executable(bench_failure_cost bench_failure_cost.cpp)
target_link_libraries(bench_failure_cost PRIVATE moorfarm_core)
add_executable(bench_rigid_cost bench_rigid_cost.cpp)
target_link_libraries(bench_rigid_cost PRIVATE moorfarm_core)
# The line kernel against its arithmetic limit, with Google Benchmark when it is installed
# (Debian libbenchmark-dev; .ci/run installs it).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_line_kernel bench_line_kernel.cpp)
  target_link_libraries(bench_line_kernel PRIVATE moorfarm_core benchmark::benchmark)
  target_compile_options(bench_line_kernel PRIVATE ${MOORFARM_OPT})
  target_compile_definitions(bench_line_kernel PRIVATE MOORFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
