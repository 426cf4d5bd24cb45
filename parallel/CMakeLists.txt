# ballast::parallel — how a scene is split over processes: recursive coordinate bisection of the grains
# on their measured cost, and the ghost copies each part needs. Plain data in, plain data out: no MPI.
add_library(ballast_parallel
  src/bisection.cpp
  src/ghosts.cpp
)
add_library(ballast::parallel ALIAS ballast_parallel)
target_include_directories(ballast_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ballast_parallel PUBLIC ballast::contact PRIVATE ballast_warnings)
