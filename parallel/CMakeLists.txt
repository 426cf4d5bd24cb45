# ballast::parallel — how a scene is split over processes: recursive coordinate bisection of the grains
# on their measured cost, and the ghost copies each part needs (plain data in, plain data out), and the
# processes of an MPI run (comm.hpp: exact global sums, failure that stops every process). MPI stays
# inside comm.cpp.
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(ballast_parallel
  src/bisection.cpp
  src/comm.cpp
  src/ghosts.cpp
  src/halo.cpp
  src/partition.cpp
)
add_library(ballast::parallel ALIAS ballast_parallel)
target_include_directories(ballast_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ballast_parallel PUBLIC ballast::solver ballast::contact ballast::base PRIVATE MPI::MPI_CXX ballast_warnings)
