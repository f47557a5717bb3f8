#pragma once
/// \file A fixed set of worker threads that run one function over contiguous index ranges and wait for all of them
/// (a fork-join barrier per call). Used to split per-vehicle work of a physics step by vehicle ranges.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hw {

/// Runs `fn(begin, end, part)` over `parts()` contiguous slices of [0, n); part 0 on the calling thread.
class WorkerPool {
 public:
  /// A pool of `threads` threads in all (the caller's plus threads - 1 workers); threads >= 1.
  explicit WorkerPool(int threads);
  /// Stops and joins the workers.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  /// Number of slices a call is split into (= threads).
  int parts() const { return parts_; }
  /// Calls fn(begin, end, part) for part = 0 .. parts()-1 with slices [begin, end) of [0, n) in order (sizes differ by
  /// at most one), concurrently, and returns when all calls have returned. Ranges below `min_per_part` items per slice
  /// run in one call on this thread (fn(0, n, 0)). An exception thrown by fn terminates the program.
  void run(int n, const std::function<void(int, int, int)>& fn, int min_per_part = 1);

 private:
  void work(int part);

  int parts_;
  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(int, int, int)>* fn_ = nullptr;
  int n_ = 0;
  std::uint64_t generation_ = 0;  // incremented per run(): a worker runs each generation once
  int pending_ = 0;               // workers still running the current generation
  bool stop_ = false;
};

/// The slice [begin, end) of [0, n) that part `part` of `parts` gets (sizes differ by at most one).
inline void slice_of(int n, int parts, int part, int& begin, int& end) {
  const int base = n / parts, extra = n % parts;
  begin = part * base + (part < extra ? part : extra);
  end = begin + base + (part < extra ? 1 : 0);
}

}  // namespace hw
