#pragma once
/// \file PNG output with stb_image_write: single images and numbered frame sequences (compressed in threads).
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_queue.hpp"
#include "render/frame_sink.hpp"

namespace hw {

/// Writes `img` as an RGB PNG to `path` (via a temporary file renamed into place); throws std::runtime_error.
void write_png(const std::string& path, const Image& img);

/// Writes frames as DIR/frame_00000.png, DIR/frame_00001.png, ... using `threads` compression threads.
class PngDirectoryWriter : public FrameSink {
 public:
  /// A writer into the existing directory `dir`.
  explicit PngDirectoryWriter(std::string dir, int threads = 2);
  ~PngDirectoryWriter() override;
  /// Queues a copy of the frame.
  void push(const Image& frame) override;
  /// Waits for all files to be written.
  void finish() override;
  /// Removes the files written so far.
  void discard() override;
  /// Frames pushed so far.
  long frames() const override { return pushed_; }
  /// Path of frame k.
  std::string frame_path(long k) const;

 private:
  void work();
  std::string dir_;
  int width_ = 0;
  int height_ = 0;
  long pushed_ = 0;
  FrameQueue queue_;
  std::vector<std::thread> threads_;
  std::mutex error_m_;
  std::string error_;
  bool finished_ = false;
};

}  // namespace hw
