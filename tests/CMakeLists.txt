# The environment of every test under mpirun: as root, OpenMPI needs its two permissions; shared-memory
# messages are copied through the shared segment, not by cross-process memory reads, which containers
# and hardened kernels often forbid (OpenMPI then fails large messages); OpenMPI's own allocations at
# exit are not ours to find, so LeakSanitizer is off (the rest of ASan is on). A process waiting for a
# message yields its core: three processes share two cores in CI, and spinning ones starve the others.
set(BALLAST_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_mpi_yield_when_idle=1;ASAN_OPTIONS=detect_leaks=0")

# One GoogleTest executable per library, mirroring the folders; each links its library alone.
foreach(lib IN ITEMS base plot geom shapegen contact parallel solver io run apps)
  if(lib IN_LIST BALLAST_BUILD_LIBRARIES)
    add_subdirectory(${lib})
  endif()
endforeach()

# The Python module's pytest suite (tests/python), run by ctest like the others.
if("python" IN_LIST BALLAST_BUILD_LIBRARIES)
  add_subdirectory(python)
endif()

# docs/ARCHITECTURE.md draws the library graph CMake builds (library_graph.txt, written at configure time).
add_test(NAME architecture_graph
         COMMAND ${CMAKE_COMMAND} -DGRAPH=${CMAKE_BINARY_DIR}/library_graph.txt -DDOC=${PROJECT_SOURCE_DIR}/docs/ARCHITECTURE.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_graph.cmake)
