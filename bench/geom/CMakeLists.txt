add_executable(bench_geom bench_geom.cpp)
target_link_libraries(bench_geom PRIVATE ballast::geom ballast::base benchmark::benchmark)
