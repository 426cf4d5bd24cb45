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
