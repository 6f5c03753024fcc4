// The counting operator new counts every form of allocation, in all threads and per thread.
// The operators are called as functions: new-expressions may be elided by the optimizer.
#include <gtest/gtest.h>

#include <new>
#include <thread>

#include <fullback/test/counting_new.h>

namespace {

using fullback::test::new_calls;
using fullback::test::thread_new_calls;

TEST(CountingNew, CountsEveryForm) {
  const long before = new_calls();
  const long here = thread_new_calls();
  ::operator delete(::operator new(16));
  ::operator delete[](::operator new[](16));
  ::operator delete(::operator new(16, std::nothrow));
  ::operator delete[](::operator new[](16, std::nothrow));
  ::operator delete(::operator new(16), 16);
  ::operator delete[](::operator new[](16), 16);
  const long all = new_calls() - before;  // read before any EXPECT: a failure message allocates
  const long mine = thread_new_calls() - here;
  EXPECT_EQ(all, 6);
  EXPECT_EQ(mine, 6);
}

TEST(CountingNew, ThreadCountIsPerThread) {
  long other = -1;
  std::thread t;
  const long before = new_calls();
  const long here = thread_new_calls();
  t = std::thread([&] {
    const long start = thread_new_calls();
    for (int i = 0; i < 10; ++i) ::operator delete(::operator new(8));
    other = thread_new_calls() - start;
  });
  t.join();
  const long all = new_calls() - before;
  const long mine = thread_new_calls() - here;
  EXPECT_EQ(other, 10);
  EXPECT_GE(all, 10);
  EXPECT_LE(mine, 1) << "std::thread may allocate its state here, nothing else";
}

}  // namespace
