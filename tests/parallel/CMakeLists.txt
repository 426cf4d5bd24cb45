add_executable(parallel_tests
  test_bisection.cpp
  test_ghosts.cpp
  test_part_pipeline.cpp
)
target_link_libraries(parallel_tests PRIVATE ballast::parallel GTest::gtest_main ballast_warnings)
gtest_discover_tests(parallel_tests DISCOVERY_TIMEOUT 60)
