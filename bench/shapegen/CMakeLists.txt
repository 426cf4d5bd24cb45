add_executable(bench_shapegen bench_shapegen.cpp)
target_link_libraries(bench_shapegen PRIVATE ballast::shapegen benchmark::benchmark ballast_warnings)
