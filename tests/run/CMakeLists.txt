# The run layer: scenes and their reader, placement, the runner, checkpoints, snapshots, the oedometer.
find_package(VTK REQUIRED COMPONENTS IOXML CommonDataModel)
add_executable(run_tests
  test_scene.cpp
  test_checkpoint.cpp
  test_snapshot.cpp
  test_scene_corpus.cpp
  test_oedometer.cpp
  test_placement.cpp
  test_runner.cpp
  test_grading.cpp
)
target_link_libraries(run_tests PRIVATE ballast::run ${VTK_LIBRARIES} GTest::gtest_main ballast_warnings)
target_compile_definitions(run_tests PRIVATE BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BALLAST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                           BALLAST_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")
gtest_discover_tests(run_tests DISCOVERY_TIMEOUT 60)
