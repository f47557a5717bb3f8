#include "render/video_writer.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace hw {
namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

}  // namespace

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const std::string full = dir + "/" + program;
    if (::access(full.c_str(), X_OK) == 0 && !std::filesystem::is_directory(full)) return full;
  }
  return "";
}

VideoWriter::VideoWriter(std::string path, int width, int height, double fps)
    : path_(std::move(path)), part_(path_ + ".part"), width_(width), height_(height), queue_(3) {
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty())
    throw std::runtime_error("ffmpeg not found on PATH: install the Debian package ffmpeg to write MP4 video");
  if (width % 2 || height % 2) throw std::runtime_error("video width and height must be even");
  std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg must give a write error, not kill us
  std::ostringstream cmd;
  cmd << shell_quote(ffmpeg) << " -nostdin -y -loglevel error -f rawvideo -pix_fmt rgba -s " << width << "x" << height
      << " -r " << fps << " -i - -c:v libx264 -preset superfast -crf 23 -pix_fmt yuv420p -movflags +faststart -f mp4 "
      << shell_quote(part_);
  pipe_ = ::popen(cmd.str().c_str(), "w");
  if (!pipe_) throw std::runtime_error("cannot start ffmpeg");
  thread_ = std::thread([this] { work(); });
}

VideoWriter::~VideoWriter() {
  if (!finished_) discard();
}

void VideoWriter::work() {
  bool failed = false;
  while (auto f = queue_.pop()) {
    if (failed) continue;
    if (std::fwrite(f->rgba.data(), 1, f->rgba.size(), pipe_) != f->rgba.size()) {
      failed = true;
      std::lock_guard lock(error_m_);
      error_ = "ffmpeg stopped accepting frames (writing " + path_ + ")";
    }
  }
}

void VideoWriter::push(const Image& frame) {
  {
    std::lock_guard lock(error_m_);
    if (!error_.empty()) throw std::runtime_error(error_);
  }
  if (frame.width != width_ || frame.height != height_) throw std::runtime_error("video frame of the wrong size");
  queue_.push({pushed_++, frame.rgba});
}

void VideoWriter::stop_thread() {
  queue_.close();
  if (thread_.joinable()) thread_.join();
}

void VideoWriter::finish() {
  if (finished_) return;
  finished_ = true;
  stop_thread();
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  std::string err;
  {
    std::lock_guard lock(error_m_);
    err = error_;
  }
  if (err.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
    err = "ffmpeg failed (status " + std::to_string(status) + ") writing " + path_;
  std::error_code ec;
  if (err.empty()) {
    std::filesystem::rename(part_, path_, ec);
    if (ec) err = "cannot write " + path_ + ": " + ec.message();
    renamed_ = !ec;
  }
  if (!err.empty()) {
    std::filesystem::remove(part_, ec);
    throw std::runtime_error(err);
  }
}

void VideoWriter::discard() {
  finished_ = true;
  stop_thread();
  if (pipe_) {
    ::pclose(pipe_);
    pipe_ = nullptr;
  }
  std::error_code ec;
  std::filesystem::remove(part_, ec);
  if (renamed_) std::filesystem::remove(path_, ec);
}

}  // namespace hw
