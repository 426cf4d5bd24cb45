# YADE text, atomic files and VTU output; VTU files are read back through VTK's own reader.
find_package(VTK REQUIRED COMPONENTS IOXML CommonDataModel)
add_executable(io_tests test_yade_text.cpp test_vtu.cpp test_pvd_binary.cpp)
target_link_libraries(io_tests PRIVATE ballast::io ${VTK_LIBRARIES} GTest::gtest_main ballast_warnings)
target_compile_definitions(io_tests PRIVATE BALLAST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(io_tests DISCOVERY_TIMEOUT 60)


# Shape library file, its YADE / VTU / JSON exports (shapegen work).
add_executable(io_shape_library_tests test_shape_library.cpp)
target_link_libraries(io_shape_library_tests PRIVATE ballast::io GTest::gtest_main ballast_warnings)
gtest_discover_tests(io_shape_library_tests DISCOVERY_TIMEOUT 60)

# Scene files for `ballast run` (solver work).
add_executable(io_scene_tests test_scene.cpp)
target_link_libraries(io_scene_tests PRIVATE ballast::io GTest::gtest_main ballast_warnings)
target_compile_definitions(io_scene_tests PRIVATE BALLAST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(io_scene_tests DISCOVERY_TIMEOUT 60)

# Simulation snapshots (grains, contacts, walls) read back through VTK.
add_executable(io_snapshot_tests test_snapshot.cpp)
target_link_libraries(io_snapshot_tests PRIVATE ballast::io ballast::solver ${VTK_LIBRARIES} GTest::gtest_main ballast_warnings)
gtest_discover_tests(io_snapshot_tests DISCOVERY_TIMEOUT 60)

# Checkpoints: bit-exact restart, deterministic files, refusal of broken ones.
add_executable(io_checkpoint_tests test_checkpoint.cpp)
target_link_libraries(io_checkpoint_tests PRIVATE ballast::io GTest::gtest_main ballast_warnings)
target_compile_definitions(io_checkpoint_tests PRIVATE BALLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(io_checkpoint_tests DISCOVERY_TIMEOUT 60)

# Broken input files for every reader (tests/io/corpus/): each must be an InputError naming file and line.
add_executable(io_corpus_tests test_corpus.cpp)
target_link_libraries(io_corpus_tests PRIVATE ballast::io GTest::gtest_main ballast_warnings)
target_compile_definitions(io_corpus_tests PRIVATE BALLAST_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus"
                           BALLAST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(io_corpus_tests DISCOVERY_TIMEOUT 60)
