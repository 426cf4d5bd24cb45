add_executable(bench_base bench_exact_sum.cpp)
target_link_libraries(bench_base PRIVATE ballast::base benchmark::benchmark ballast_warnings)
