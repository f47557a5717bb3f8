#pragma once
/// \file MP4 output: raw RGBA frames piped to an ffmpeg process (libx264, yuv420p) from a writer thread.
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

#include "render/frame_queue.hpp"
#include "render/frame_sink.hpp"

namespace hw {

/// Full path of `program` found on PATH, or "" if there is none.
std::string find_on_path(const std::string& program);

/// Encodes frames into `path` (written as path + ".part", renamed when ffmpeg succeeds).
class VideoWriter : public FrameSink {
 public:
  /// Starts ffmpeg for width x height (both even) frames at `fps`; throws std::runtime_error if ffmpeg is missing.
  VideoWriter(std::string path, int width, int height, double fps);
  ~VideoWriter() override;
  /// Queues a copy of the frame (it must have the writer's size).
  void push(const Image& frame) override;
  /// Closes the pipe, waits for ffmpeg and renames the file into place.
  void finish() override;
  /// Stops ffmpeg and removes the partial file.
  void discard() override;
  /// Frames pushed so far.
  long frames() const override { return pushed_; }

 private:
  void work();
  void stop_thread();
  std::string path_;
  std::string part_;
  int width_;
  int height_;
  std::FILE* pipe_ = nullptr;
  long pushed_ = 0;
  FrameQueue queue_;
  std::thread thread_;
  std::mutex error_m_;
  std::string error_;
  bool finished_ = false;
  bool renamed_ = false;
};

}  // namespace hw
