add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE ballast::solver ballast::io benchmark::benchmark ballast_warnings)
target_compile_definitions(bench_solver PRIVATE BALLAST_PACKING_FILE="${PROJECT_SOURCE_DIR}/data/yade-packing-241.txt")

add_executable(bench_crushing bench_crushing.cpp)
target_link_libraries(bench_crushing PRIVATE ballast::solver ballast::io benchmark::benchmark ballast_warnings)
target_compile_definitions(bench_crushing PRIVATE BALLAST_PACKING_FILE="${PROJECT_SOURCE_DIR}/data/yade-packing-241.txt")

add_executable(bench_bed bench_bed.cpp)
target_link_libraries(bench_bed PRIVATE ballast::solver ballast::io benchmark::benchmark ballast_warnings)
target_compile_definitions(bench_bed PRIVATE BALLAST_PACKING_FILE="${PROJECT_SOURCE_DIR}/data/yade-packing-241.txt")

add_executable(bench_bed_load bench_bed_load.cpp)
target_link_libraries(bench_bed_load PRIVATE ballast::run ballast::solver ballast::io benchmark::benchmark ballast_warnings)
target_compile_definitions(bench_bed_load PRIVATE BALLAST_PACKING_FILE="${PROJECT_SOURCE_DIR}/data/yade-packing-241.txt")

# A measurement of the oedometer's floor-cylinder corner (docs/oedometer.md), not a timing.
add_executable(measure_corner measure_corner.cpp)
target_link_libraries(measure_corner PRIVATE ballast::run ballast::solver ballast::contact ballast::geom ballast_warnings)
