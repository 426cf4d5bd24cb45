# The `ballast` executable: one subcommand per file.
find_package(CLI11 REQUIRED)
add_executable(ballast
  main.cpp
  cmd_intersect.cpp
  cmd_shapes.cpp
  cmd_run.cpp
)
target_link_libraries(ballast PRIVATE ballast::io ballast::geom CLI11::CLI11 ballast_warnings)
