#include <fullback/test/counting_new.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_new_calls{0};   // test instrumentation only
thread_local long tl_new_calls = 0;

void* counted_malloc(std::size_t n) noexcept {
  g_new_calls.fetch_add(1, std::memory_order_relaxed);
  ++tl_new_calls;
  return std::malloc(n ? n : 1);
}
}  // namespace

namespace fullback::test {
long new_calls() { return g_new_calls.load(std::memory_order_relaxed); }
long thread_new_calls() { return tl_new_calls; }
}  // namespace fullback::test

// GCC 12 (notably under ASan) pairs an inlined sized delete with another allocation and warns;
// every form here is malloc/free.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  if (void* p = counted_malloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_malloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_malloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
