# Decomposition of the wide beds over R parts: shares, ghosts and halo bytes per step (issue: MPI).
add_executable(bench_decomposition bench_decomposition.cpp)
target_link_libraries(bench_decomposition PRIVATE ballast::parallel ballast::solver ballast::io benchmark::benchmark ballast_warnings)
target_compile_definitions(bench_decomposition PRIVATE BALLAST_PACKING_FILE="${PROJECT_SOURCE_DIR}/data/yade-packing-241.txt")
