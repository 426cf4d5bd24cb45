# ballast::python — the pybind11 module `ballast` (docs/python.md): the extension ballast._ballast and
# the package's Python files, laid out in ${CMAKE_BINARY_DIR}/python/ballast/. Built for Debian's
# /usr/bin/python3 when present (python3-numpy and python3-pytest are installed for that interpreter).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(package_dir ${CMAKE_BINARY_DIR}/python/ballast)

pybind11_add_module(ballast_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/geom.cpp
  src/shapegen.cpp
  src/scene.cpp
  src/session.cpp
  src/session_state.cpp
  src/command.cpp
)
add_library(ballast::python ALIAS ballast_python)
set_target_properties(ballast_python PROPERTIES OUTPUT_NAME _ballast LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_compile_definitions(ballast_python PRIVATE BALLAST_VERSION="${PROJECT_VERSION}")
target_link_libraries(ballast_python PRIVATE ballast::run ballast::solver ballast::io ballast::shapegen ballast::geom
                      Python3::NumPy ballast_warnings)

# The package's Python files are copied next to the extension at build time.
set(python_files __init__.py _numpy.py scene.py outputs.py oedometer.py)
set(copied "")
foreach(f IN LISTS python_files)
  add_custom_command(OUTPUT ${package_dir}/${f} COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/ballast/${f} ${package_dir}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ballast/${f} VERBATIM)
  list(APPEND copied ${package_dir}/${f})
endforeach()

# Where this build's numpy lives, for an interpreter of the same version that has no numpy of its own
# (pyenv's python3 on PATH beside Debian's python3-numpy): ballast/_numpy.py adds only that numpy.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, os; print(os.path.dirname(numpy.__file__))"
                OUTPUT_VARIABLE numpy_dir OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(numpy_link_dir ${CMAKE_BINARY_DIR}/python/numpy-of-build)
file(MAKE_DIRECTORY ${numpy_link_dir})
file(CREATE_LINK ${numpy_dir} ${numpy_link_dir}/numpy SYMBOLIC)
file(WRITE ${CMAKE_BINARY_DIR}/python/build_info.py.in
     "# Written by CMake (python/CMakeLists.txt).\n"
     "PYTHON_VERSION = (${Python3_VERSION_MAJOR}, ${Python3_VERSION_MINOR})\n"
     "NUMPY_PATH = \"${numpy_link_dir}\"\n")
configure_file(${CMAKE_BINARY_DIR}/python/build_info.py.in ${package_dir}/_build_info.py COPYONLY)
add_custom_target(ballast_python_files ALL DEPENDS ${copied})
add_dependencies(ballast_python ballast_python_files)

# `python3 -c "import ballast"` after the build: a ballast.pth naming ${CMAKE_BINARY_DIR}/python in the
# site-packages of the interpreter built for and of the python3 on PATH (when it is another one of the
# same version). Off for sanitizer builds: their module loads only with the sanitizer runtime preloaded.
if(BALLAST_SANITIZE OR NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  set(pth_default OFF)
else()
  set(pth_default ON)
endif()
option(BALLAST_PYTHON_PTH "Write ballast.pth into the interpreters' site-packages at build time" ${pth_default})
find_program(BALLAST_PATH_PYTHON3 NAMES python3 NO_CACHE)
set(BALLAST_PTH_PYTHONS ${Python3_EXECUTABLE})
if(BALLAST_PATH_PYTHON3 AND NOT BALLAST_PATH_PYTHON3 STREQUAL Python3_EXECUTABLE)
  list(APPEND BALLAST_PTH_PYTHONS ${BALLAST_PATH_PYTHON3})
endif()
set(BALLAST_PTH_PYTHONS ${BALLAST_PTH_PYTHONS} PARENT_SCOPE)
set(BALLAST_PYTHON_PACKAGE_ROOT ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
if(BALLAST_PYTHON_PTH)
  # Run at every build (it is cheap), so a .pth that was removed comes back.
  set(pth_commands "")
  foreach(py IN LISTS BALLAST_PTH_PYTHONS)
    list(APPEND pth_commands COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/write_pth.py ${CMAKE_BINARY_DIR}/python
         ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})
  endforeach()
  add_custom_target(ballast_python_pth ALL ${pth_commands} VERBATIM)
  add_dependencies(ballast_python_pth ballast_python)
endif()
