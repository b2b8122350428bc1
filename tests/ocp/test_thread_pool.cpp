#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <stdexcept>
#include <vector>

#include "predgait/core/error.hpp"
#include "predgait/core/thread_pool.hpp"

using predgait::ThreadPool;

TEST(ThreadPool, VisitsEveryIndexOnceWithValidWorkerIds) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    std::vector<std::atomic<int>> hits(1000);
    std::atomic<bool> badWorker{false};
    pool.parallelFor(1000, [&](int i, int w) {
      hits[i]++;
      if (w < 0 || w >= threads) badWorker = true;
    });
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
    EXPECT_FALSE(badWorker);
  }
}

TEST(ThreadPool, ReusableAndHandlesEmptyLoops) {
  ThreadPool pool(2);
  pool.parallelFor(0, [](int, int) { FAIL(); });
  long total = 0;
  for (int round = 0; round < 200; ++round) {
    std::vector<long> part(17, 0);
    pool.parallelFor(17, [&](int i, int) { part[i] = i + round; });
    for (long v : part) total += v;
  }
  EXPECT_EQ(total, 200L * (16 * 17 / 2) + 17L * (199 * 200 / 2));
}

TEST(ThreadPool, RethrowsTheLowestIndexException) {
  ThreadPool pool(3);
  try {
    pool.parallelFor(50, [](int i, int) {
      if (i == 7 || i == 31) throw std::runtime_error("fail " + std::to_string(i));
    });
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "fail 7");
  }
  // Still usable afterwards.
  std::atomic<int> n{0};
  pool.parallelFor(10, [&](int, int) { n++; });
  EXPECT_EQ(n.load(), 10);
}

TEST(ThreadPool, NestedLoopsRunInline) {
  ThreadPool pool(2);
  std::vector<std::atomic<int>> hits(4 * 5);
  pool.parallelFor(4, [&](int i, int) { pool.parallelFor(5, [&](int j, int) { hits[i * 5 + j]++; }); });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
}

// Asking for absurd thread counts is a clear error, not an attempt.
TEST(ThreadPool, RefusesCountsOutsideItsRange) {
  for (int threads : {-1, ThreadPool::kMaxThreads + 1, 100000}) {
    try {
      ThreadPool pool(threads);
      ADD_FAILURE() << threads << " threads accepted";
    } catch (const predgait::Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(threads)), std::string::npos) << e.what();
    }
  }
  ThreadPool most(ThreadPool::kMaxThreads);  // the cap itself is allowed
  EXPECT_EQ(most.size(), ThreadPool::kMaxThreads);
}

// When the system cannot start the threads (here: an address-space limit
// that leaves no room for their stacks), the pool stops the ones it started
// and throws; it used to hang or abort. Run in a child so the limit and a
// possible hang (ended by alarm) stay out of the test process.
TEST(ThreadPool, ThreadCreationFailureIsAClearErrorNotAHang) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves the address space the limit is made of";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer reserves the address space the limit is made of";
#endif
#endif
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::alarm(20);
    long pages = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
      if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
      std::fclose(f);
    }
    const rlim_t now = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
    const struct rlimit limit = {now + (64u << 20), now + (64u << 20)};  // room for a few 8 MB stacks only
    if (now == 0 || ::setrlimit(RLIMIT_AS, &limit) != 0) ::_exit(4);
    try {
      ThreadPool pool(200);
      ::_exit(1);  // all 200 started: the limit did not bite
    } catch (const predgait::Error& e) {
      ::_exit(std::string(e.what()).find("could not start thread") != std::string::npos ? 0 : 2);
    } catch (...) {
      ::_exit(3);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child hung (alarm) or crashed: signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no failure provoked, 2: unclear message, 3: other exception, 4: setup";
}
