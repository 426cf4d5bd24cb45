add_executable(contact_tests
  test_broad_phase.cpp
  test_narrow_phase.cpp
  test_walls.cpp
  test_pipeline.cpp
  test_pipeline_state.cpp
  test_pipeline_carry.cpp
)
target_link_libraries(contact_tests PRIVATE ballast::contact GTest::gtest_main ballast_warnings)
gtest_discover_tests(contact_tests DISCOVERY_TIMEOUT 60)
