# Benchmarks print measured numbers; they are not tests. Run bench/run.sh.
add_executable(mgr_bench_runtime runtime_bench.cpp)
target_link_libraries(mgr_bench_runtime PRIVATE mgr_core)
target_compile_definitions(mgr_bench_runtime PRIVATE MGR_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
add_executable(mgr_bench_catalog catalog_bench.cpp)
target_link_libraries(mgr_bench_catalog PRIVATE mgr_core)
add_executable(mgr_bench_fit fit_bench.cpp)
target_link_libraries(mgr_bench_fit PRIVATE mgr_core)
target_compile_definitions(mgr_bench_fit PRIVATE MGR_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
