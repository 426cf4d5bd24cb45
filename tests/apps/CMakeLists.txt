# `ballast intersect` run as a user would: the built executable, its output and exit codes.
add_executable(apps_intersect_tests test_intersect_cli.cpp)
target_link_libraries(apps_intersect_tests PRIVATE GTest::gtest_main ballast_warnings)
target_compile_definitions(apps_intersect_tests PRIVATE BALLAST_EXE="$<TARGET_FILE:ballast>"
                           BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(apps_intersect_tests ballast)
gtest_discover_tests(apps_intersect_tests DISCOVERY_TIMEOUT 60)

# `ballast oedometer`: scene and option errors, a miniature of the soft preset, the presets' scenes.
add_executable(apps_oedometer_tests test_oedometer_cli.cpp)
target_link_libraries(apps_oedometer_tests PRIVATE GTest::gtest_main ballast_warnings)
target_compile_definitions(apps_oedometer_tests PRIVATE BALLAST_EXE="$<TARGET_FILE:ballast>"
                           BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(apps_oedometer_tests ballast)
gtest_discover_tests(apps_oedometer_tests DISCOVERY_TIMEOUT 60)


# `ballast shapes`: exit code 2 and a message naming the option for bad parameters, reproducible output.
add_test(NAME apps_shapes_cli
         COMMAND ${CMAKE_COMMAND} -DBALLAST=$<TARGET_FILE:ballast> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/shapes_cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/test_shapes_cli.cmake)

# `ballast run`: outputs of an example scene; exit code 2 naming file, line and key for bad scenes.
add_test(NAME apps_run_cli
         COMMAND ${CMAKE_COMMAND} -DBALLAST=$<TARGET_FILE:ballast> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_cli
                 -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples -P ${CMAKE_CURRENT_SOURCE_DIR}/test_run_cli.cmake)

# Interrupt by a real SIGTERM and `--restart`: the same bytes as an uninterrupted run.
add_executable(apps_restart_tests test_restart_cli.cpp)
target_link_libraries(apps_restart_tests PRIVATE GTest::gtest_main ballast_warnings)
target_compile_definitions(apps_restart_tests PRIVATE BALLAST_EXE="$<TARGET_FILE:ballast>"
                           BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(apps_restart_tests ballast)
gtest_discover_tests(apps_restart_tests DISCOVERY_TIMEOUT 60)

# `ballast plot`: both figures of synthetic run folders in every format (PNGs read back through cairo);
# exit code 2 naming file and line or the bad --format, nothing written.
add_executable(apps_plot_cli_tests test_plot_cli.cpp)
target_include_directories(apps_plot_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/plot)
target_link_libraries(apps_plot_cli_tests PRIVATE ballast::plot PkgConfig::CAIRO GTest::gtest_main ballast_warnings)
target_compile_definitions(apps_plot_cli_tests PRIVATE BALLAST_EXE="$<TARGET_FILE:ballast>")
add_dependencies(apps_plot_cli_tests ballast)
gtest_discover_tests(apps_plot_cli_tests DISCOVERY_TIMEOUT 60)

# The broken-file corpus through `ballast run` and `ballast intersect`: exit code 2, file and line, no output.
add_executable(apps_corpus_tests test_corpus_cli.cpp)
target_link_libraries(apps_corpus_tests PRIVATE GTest::gtest_main ballast_warnings)
target_compile_definitions(apps_corpus_tests PRIVATE BALLAST_EXE="$<TARGET_FILE:ballast>"
                           BALLAST_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")
add_dependencies(apps_corpus_tests ballast)
gtest_discover_tests(apps_corpus_tests DISCOVERY_TIMEOUT 60)

# `mpirun -n R ballast run` and `ballast oedometer`: 1, 2 and 3 processes (oversubscribed on small
# machines) with 1 or 2 threads give the plain run's bytes, snapshots as one dataset (read back by VTK);
# refusals stop every process. The environment is the MPI tests' (tests/parallel).
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(apps_mpi_run_tests test_mpi_run_cli.cpp)
string(REPLACE ";" "," mpi_env "${BALLAST_MPI_ENV}")
find_package(VTK REQUIRED COMPONENTS IOXML CommonDataModel)
target_link_libraries(apps_mpi_run_tests PRIVATE ${VTK_LIBRARIES} GTest::gtest_main ballast_warnings)
target_compile_definitions(apps_mpi_run_tests PRIVATE BALLAST_EXE="$<TARGET_FILE:ballast>"
                           BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MPIEXEC="${MPIEXEC_EXECUTABLE}"
                           MPI_ENV="${mpi_env}")
add_dependencies(apps_mpi_run_tests ballast)
gtest_discover_tests(apps_mpi_run_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
