add_executable(shapegen_tests
  test_voronoi.cpp
  test_generator.cpp
  test_rotation.cpp
  test_statistics.cpp
)
target_link_libraries(shapegen_tests PRIVATE ballast::shapegen GTest::gtest_main ballast_warnings)
gtest_discover_tests(shapegen_tests DISCOVERY_TIMEOUT 60)
