

# Shape library file, its YADE / VTU / JSON exports (shapegen work).
add_executable(io_shape_library_tests test_shape_library.cpp)
target_link_libraries(io_shape_library_tests PRIVATE ballast::io GTest::gtest_main ballast_warnings)
gtest_discover_tests(io_shape_library_tests DISCOVERY_TIMEOUT 60)
