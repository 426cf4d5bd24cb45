// A counting global allocator for the "no allocation once warm" tests. Include it in exactly one
// source file of a test executable: it replaces the global operator new and delete (every plain,
// array and nothrow form, so that each allocation is released by its own kind — AddressSanitizer
// checks that) and counts every allocation in ballast::test::allocations.
#pragma once

#include "allocation_count.hpp"

#include <cstdlib>
#include <new>

// GCC flags free() in a replaced operator delete as mismatched once it inlines the replaced operator
// new: a false positive, malloc and free are the pair here.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t n) {
  ++ballast::test::allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++ballast::test::allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return ::operator new(n, std::nothrow); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
