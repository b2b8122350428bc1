#pragma once
// A small fixed-size pool of worker threads for data-parallel loops (the
// nodes of a transcription). Work items must be independent: the pool gives
// no ordering guarantee, so callers keep results bit-identical whatever the
// thread count by writing disjoint outputs and doing reductions afterwards,
// serially, in a fixed order.
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace predgait {

class ThreadPool {
public:
  /// The most threads a pool accepts: far beyond any useful evaluation
  /// parallelism, well below what exhausts a process.
  static constexpr int kMaxThreads = 256;

  /// `threads` workers in all, the calling thread included (so 1 means no
  /// extra thread, everything runs inline); 0 picks the hardware concurrency.
  /// Throws predgait::Error for a count outside [0, kMaxThreads] or if the
  /// system cannot start the threads (those already started are stopped).
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Number of workers (including the caller), at least 1.
  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// Calls fn(index, worker) for every index in [0, count) and returns once
  /// all calls have finished. `worker` lies in [0, size()) and identifies
  /// the thread, so per-thread scratch memory can be indexed by it. If calls
  /// throw, the exception of the lowest index is rethrown here (after every
  /// other call has finished). Called from inside a task, or while another
  /// thread's loop is running, the loop runs inline on the calling thread.
  void parallelFor(int count, const std::function<void(int index, int worker)>& fn);

  /// The hardware concurrency (at least 1).
  static int hardwareThreads();

private:
  void workerLoop(int worker);
  void stopWorkers();
  void runTasks(int worker);

  std::vector<std::thread> workers_;
  std::mutex loopMutex_;  // one loop at a time
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::uint64_t generation_ = 0;
  bool stopping_ = false;
  const std::function<void(int, int)>* task_ = nullptr;
  int count_ = 0;
  int next_ = 0;           // next index to hand out (guarded by mutex_)
  int busyWorkers_ = 0;    // extra workers still inside the current loop
  int errorIndex_ = -1;
  std::exception_ptr error_;
};

}  // namespace predgait
