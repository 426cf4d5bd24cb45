# ballast::base — what every layer shares: error types, atomic file writes, the byte streams of saved
# state, the exact sum of doubles, the worker pool and the random-number generator. Depends on the
# standard library alone.
add_library(ballast_base
  src/errors.cpp
  src/files.cpp
  src/byte_stream.cpp
  src/exact_sum.cpp
  src/worker_pool.cpp
)
add_library(ballast::base ALIAS ballast_base)
target_include_directories(ballast_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ballast_base PUBLIC Threads::Threads PRIVATE ballast_warnings)
