#pragma once
/// \file A bounded queue of frames between the renderer and one or more writer threads.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <deque>
#include <vector>

namespace hw {

/// One queued frame: its index in the sequence and its RGBA bytes.
struct QueuedFrame {
  long index = 0;                    ///< 0-based frame number
  std::vector<std::uint8_t> rgba;    ///< pixels, top row first
};

/// Blocking bounded FIFO: push() waits while full, pop() waits while empty and returns nothing once closed.
class FrameQueue {
 public:
  /// A queue holding at most `capacity` frames.
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity) {}
  /// Adds a frame, waiting while the queue is full; returns false if the queue was closed.
  bool push(QueuedFrame f) {
    std::unique_lock lock(m_);
    not_full_.wait(lock, [&] { return closed_ || q_.size() < capacity_; });
    if (closed_) return false;
    q_.push_back(std::move(f));
    not_empty_.notify_one();
    return true;
  }
  /// Takes the oldest frame, waiting while empty; empty once closed and drained.
  std::optional<QueuedFrame> pop() {
    std::unique_lock lock(m_);
    not_empty_.wait(lock, [&] { return closed_ || !q_.empty(); });
    if (q_.empty()) return std::nullopt;
    QueuedFrame f = std::move(q_.front());
    q_.pop_front();
    not_full_.notify_one();
    return f;
  }
  /// No more frames: wakes every waiter.
  void close() {
    std::lock_guard lock(m_);
    closed_ = true;
    not_empty_.notify_all();
    not_full_.notify_all();
  }

 private:
  std::size_t capacity_;
  std::mutex m_;
  std::condition_variable not_full_, not_empty_;
  std::deque<QueuedFrame> q_;
  bool closed_ = false;
};

}  // namespace hw
