# Benchmark programs (timed commands, not tests): see README "Performance".
add_executable(bench_failure_cost bench_failure_cost.cpp)
target_link_libraries(bench_failure_cost PRIVATE moorfarm_core)
add_executable(bench_rigid_cost bench_rigid_cost.cpp)
target_link_libraries(bench_rigid_cost PRIVATE moorfarm_core)
