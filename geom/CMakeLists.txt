# ballast::geom — the geometry kernel. Public headers use Eigen (and base's byte streams) only; CGAL stays
# inside the .cpp files.
add_library(ballast_geom
  src/polyhedron.cpp
  src/polyhedron_block.cpp
  src/separation.cpp
  src/intersection.cpp
  src/intersection_dual.cpp
  src/intersection_structure.cpp
  src/plane_fit.cpp
  src/plane_cut.cpp
  src/state_io.cpp
)
add_library(ballast::geom ALIAS ballast_geom)
target_include_directories(ballast_geom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ballast_geom PUBLIC ballast::base Eigen3::Eigen PRIVATE CGAL::CGAL ballast_warnings)
