cmake_minimum_required(VERSION 3.25)
project(ballast VERSION 0.1.0 DESCRIPTION "DEM of railway ballast with convex polyhedral grains" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BALLAST_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BALLAST_BUILD_BENCH "Build the Google Benchmark kernels" ON)
option(BALLAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings for our own code only; third-party headers come in as SYSTEM through imported targets.
add_library(ballast_warnings INTERFACE)
target_compile_options(ballast_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(BALLAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)

# Libraries in dependency order.
# Empty: all of them. A subset (with what it needs) can be built with -DBALLAST_LIBRARIES="base;geom;io".
set(BALLAST_LIBRARIES "" CACHE STRING "Library folders to build, in dependency order (empty: all)")
set(BALLAST_BUILD_LIBRARIES ${BALLAST_LIBRARIES})
if(NOT BALLAST_BUILD_LIBRARIES)
  set(BALLAST_BUILD_LIBRARIES base plot geom shapegen contact solver parallel io run python apps)
endif()
# The Python module (python/) links the static libraries into a shared object: they are compiled as
# position-independent code then (it changes no result: the same instructions' arithmetic, relocated).
if("python" IN_LIST BALLAST_BUILD_LIBRARIES)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
foreach(lib IN LISTS BALLAST_BUILD_LIBRARIES)
  add_subdirectory(${lib})
endforeach()

if(BALLAST_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(BALLAST_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# The library graph as CMake builds it (each target's direct ballast dependencies), for the test that
# checks docs/ARCHITECTURE.md draws the same one.
set(graph "")
foreach(lib IN LISTS BALLAST_BUILD_LIBRARIES)
  set(target ballast_${lib})
  if(lib STREQUAL "apps")
    set(target ballast)
  endif()
  get_target_property(links ${target} LINK_LIBRARIES)
  set(deps "")
  foreach(l IN LISTS links)
    if(l MATCHES "^ballast::([a-z]+)$")
      list(APPEND deps ${CMAKE_MATCH_1})
    endif()
  endforeach()
  list(JOIN deps " " deps)
  string(APPEND graph "${lib}: ${deps}\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/library_graph.txt "${graph}")
