add_executable(base_tests
  test_byte_stream.cpp
  test_exact_sum.cpp
  test_files.cpp
  test_random.cpp
  test_worker_pool.cpp
)
# MPFR (a CGAL dependency) is the independent oracle of the exact sum.
find_library(BALLAST_MPFR mpfr REQUIRED)
find_library(BALLAST_GMP gmp REQUIRED)
target_link_libraries(base_tests PRIVATE ballast::base GTest::gtest_main ballast_warnings ${BALLAST_MPFR} ${BALLAST_GMP})
gtest_discover_tests(base_tests DISCOVERY_TIMEOUT 60)
