# ballast::solver — bodies, materials, contact law, integration, damping, loads, energies, contact network.
# Boost.Graph (header-only) appears only in network.hpp.
find_package(Boost REQUIRED)
add_library(ballast_solver
  src/simulation.cpp
  src/time_function.cpp
  src/network.cpp
)
add_library(ballast::solver ALIAS ballast_solver)
target_include_directories(ballast_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ballast_solver PUBLIC ballast::contact ballast::geom Boost::headers Threads::Threads PRIVATE ballast_warnings)
