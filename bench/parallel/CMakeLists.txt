# Decomposition of the wide beds over R parts: shares, ghosts and halo bytes per step (issue: MPI).
add_executable(bench_decomposition bench_decomposition.cpp)
target_link_libraries(bench_decomposition PRIVATE ballast::parallel ballast::solver ballast::io benchmark::benchmark ballast_warnings)
target_compile_definitions(bench_decomposition PRIVATE BALLAST_PACKING_FILE="${PROJECT_SOURCE_DIR}/data/yade-packing-241.txt")

# The wide bed over the processes of mpirun (or in one process): time per step, ghosts, halo bytes.
add_executable(bench_mpi_bed bench_mpi_bed.cpp)
target_link_libraries(bench_mpi_bed PRIVATE ballast::parallel ballast::solver ballast::io ballast_warnings)
target_compile_definitions(bench_mpi_bed PRIVATE BALLAST_PACKING_FILE="${PROJECT_SOURCE_DIR}/data/yade-packing-241.txt")
