#include "src/sim/worker_pool.hpp"

namespace hw {

WorkerPool::WorkerPool(int threads) : parts_(threads < 1 ? 1 : threads) {
  workers_.reserve(static_cast<std::size_t>(parts_ - 1));
  for (int p = 1; p < parts_; ++p) workers_.emplace_back([this, p] { work(p); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::run(int n, const std::function<void(int, int, int)>& fn, int min_per_part) {
  const int parts = this->parts();
  if (parts == 1 || n < parts * min_per_part) {
    fn(0, n, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    fn_ = &fn;
    n_ = n;
    pending_ = parts - 1;
    ++generation_;
  }
  start_.notify_all();
  int begin, end;
  slice_of(n, parts, 0, begin, end);
  fn(begin, end, 0);
  std::unique_lock<std::mutex> lock(mu_);
  done_.wait(lock, [this] { return pending_ == 0; });
  fn_ = nullptr;
}

void WorkerPool::work(int part) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(int, int, int)>* fn;
    int n;
    {
      std::unique_lock<std::mutex> lock(mu_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      fn = fn_;
      n = n_;
    }
    int begin, end;
    slice_of(n, parts(), part, begin, end);
    (*fn)(begin, end, part);
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

}  // namespace hw
