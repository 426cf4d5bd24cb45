add_executable(parallel_tests
  test_bisection.cpp
  test_ghosts.cpp
  test_halo.cpp
  test_part_pipeline.cpp
)
target_link_libraries(parallel_tests PRIVATE ballast::parallel GTest::gtest_main ballast_warnings)
gtest_discover_tests(parallel_tests DISCOVERY_TIMEOUT 60)

# Under mpirun (in BALLAST_MPI_ENV, tests/CMakeLists.txt): exact sums and the halo exchange across 1, 2
# and 3 processes, and a failure that stops them all; three processes on two cores need --oversubscribe.
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(mpi_check mpi_check.cpp)
target_link_libraries(mpi_check PRIVATE ballast::parallel ballast_warnings)
foreach(n IN ITEMS 1 2 3)
  add_test(NAME parallel_mpi_sum_${n}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe $<TARGET_FILE:mpi_check> sum)
  set_tests_properties(parallel_mpi_sum_${n} PROPERTIES ENVIRONMENT "${BALLAST_MPI_ENV}" TIMEOUT 60 RUN_SERIAL TRUE)
  add_test(NAME parallel_mpi_halo_${n}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe $<TARGET_FILE:mpi_check> halo)
  set_tests_properties(parallel_mpi_halo_${n} PROPERTIES ENVIRONMENT "${BALLAST_MPI_ENV}" TIMEOUT 60 RUN_SERIAL TRUE)
endforeach()
add_test(NAME parallel_mpi_failure_stops_all
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${MPIEXEC_EXECUTABLE};${MPIEXEC_NUMPROC_FLAG};3;--oversubscribe;$<TARGET_FILE:mpi_check>;fail"
                 -DEXPECT_CODE=3 "-DEXPECT=ballast: rank 2 of 3: a deliberate failure" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_failing.cmake)
set_tests_properties(parallel_mpi_failure_stops_all PROPERTIES ENVIRONMENT "${BALLAST_MPI_ENV}" TIMEOUT 90 RUN_SERIAL TRUE)
