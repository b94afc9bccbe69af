// The allocation tests' global operator new, counting every call (include it in one file of a
// test executable only: it replaces the program's operator new and delete).
#pragma once
#include <cstddef>
#include <cstdlib>
#include <new>

inline std::size_t g_allocations = 0;

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// (g++ 12, inlining a vector's delete into its test, takes this free for one of malloc's
// mismatched with new: the new it pairs with is the one above, which is malloc.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
