# The `ballast` executable: one subcommand per file.
find_package(CLI11 REQUIRED)

add_executable(ballast
  main.cpp
  interrupt.cpp
  cmd_intersect.cpp
  cmd_shapes.cpp
  cmd_run.cpp
  cmd_oedometer.cpp
  cmd_plot.cpp
  run_args.cpp
)
target_link_libraries(ballast PRIVATE ballast::run ballast::parallel ballast::plot ballast::io ballast::geom CLI11::CLI11 ballast_warnings)
