#pragma once
/// \file Somewhere frames go (a video, a directory of PNG files), written in the background.
#include "render/image.hpp"

namespace hw {

/// A consumer of frames of one size; push() copies the frame, finish() waits until everything is written.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Queues a copy of `frame` (blocks while the queue is full); throws std::runtime_error after a write failure.
  virtual void push(const Image& frame) = 0;
  /// Writes what is queued and closes the output; throws std::runtime_error on failure.
  virtual void finish() = 0;
  /// Deletes whatever was written (after a failure elsewhere); safe to call after finish().
  virtual void discard() = 0;
  /// Frames pushed so far.
  virtual long frames() const = 0;
};

}  // namespace hw
