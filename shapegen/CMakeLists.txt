# ballast::shapegen — Voronoi grains (paper section 2), shape statistics. CGAL only inside the .cpp files.
add_library(ballast_shapegen
  src/random.cpp
  src/voronoi.cpp
  src/voronoi_delaunay.cpp
  src/generator.cpp
  src/statistics.cpp
)
add_library(ballast::shapegen ALIAS ballast_shapegen)
target_include_directories(ballast_shapegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ballast_shapegen PUBLIC ballast::geom PRIVATE CGAL::CGAL ballast_warnings)
