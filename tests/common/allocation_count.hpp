// The count that counting_allocator.hpp keeps, for the other source files of its test executable.
#pragma once

#include <atomic>

namespace ballast::test {
inline std::atomic<long> allocations{0};
}
