add_executable(geom_tests
  test_polyhedron.cpp
  test_polyhedron_block.cpp
  test_separation.cpp
  test_intersection.cpp
  test_state_io.cpp
  test_plane_cut.cpp
)
target_link_libraries(geom_tests PRIVATE ballast::geom GTest::gtest_main ballast_warnings)
gtest_discover_tests(geom_tests DISCOVERY_TIMEOUT 60)
