#include "predgait/core/thread_pool.hpp"

#include <algorithm>
#include <string>
#include <system_error>

#include "predgait/core/error.hpp"

namespace predgait {

namespace {
// Set on pool worker threads and on a caller while it runs a loop, so that
// a nested parallelFor runs inline instead of deadlocking.
thread_local bool insideLoop = false;
}  // namespace

int ThreadPool::hardwareThreads() {
  return std::max(1u, std::thread::hardware_concurrency());
}

ThreadPool::ThreadPool(int threads) {
  if (threads < 0 || threads > kMaxThreads)
    throw Error("thread pool: " + std::to_string(threads) + " threads asked for; 0 (one per core) to " +
                std::to_string(kMaxThreads) + " allowed");
  if (threads == 0) threads = std::min(hardwareThreads(), kMaxThreads);
  workers_.reserve(threads - 1);
  try {
    for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { workerLoop(w); });
  } catch (const std::system_error& e) {
    // A constructor that throws runs no destructor: stop the threads that
    // did start here, or their joinable std::thread objects terminate the
    // process (and they would wait forever for work).
    const size_t started = workers_.size();
    stopWorkers();
    throw Error("thread pool: could not start thread " + std::to_string(started + 2) + " of " +
                std::to_string(threads) + " (" + e.what() + "); ask for fewer threads");
  }
}

void ThreadPool::stopWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
  workers_.clear();
}

ThreadPool::~ThreadPool() { stopWorkers(); }

void ThreadPool::runTasks(int worker) {
  for (;;) {
    int index;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= count_) return;
      index = next_++;
    }
    try {
      (*task_)(index, worker);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (errorIndex_ < 0 || index < errorIndex_) {
        errorIndex_ = index;
        error_ = std::current_exception();
      }
    }
  }
}

void ThreadPool::workerLoop(int worker) {
  insideLoop = true;
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    runTasks(worker);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --busyWorkers_;
    }
    done_.notify_one();
  }
}

void ThreadPool::parallelFor(int count, const std::function<void(int, int)>& fn) {
  if (count <= 0) return;
  std::unique_lock<std::mutex> loopLock(loopMutex_, std::defer_lock);
  if (workers_.empty() || count == 1 || insideLoop || !loopLock.try_lock()) {
    // Inline: same calls, same exception rule (lowest index wins).
    std::exception_ptr first;
    for (int i = 0; i < count; ++i) {
      try {
        fn(i, 0);
      } catch (...) {
        if (!first) first = std::current_exception();
      }
    }
    if (first) std::rethrow_exception(first);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &fn;
    count_ = count;
    next_ = 0;
    errorIndex_ = -1;
    error_ = nullptr;
    busyWorkers_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  wake_.notify_all();
  insideLoop = true;
  runTasks(0);
  insideLoop = false;
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busyWorkers_ == 0; });
    task_ = nullptr;
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace predgait
