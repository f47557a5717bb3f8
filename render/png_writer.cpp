#include "render/png_writer.hpp"

#include <stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace hw {
namespace {

std::vector<std::uint8_t> to_rgb(const std::uint8_t* rgba, std::size_t pixels) {
  std::vector<std::uint8_t> rgb(pixels * 3);
  for (std::size_t k = 0; k < pixels; ++k) {
    rgb[3 * k] = rgba[4 * k];
    rgb[3 * k + 1] = rgba[4 * k + 1];
    rgb[3 * k + 2] = rgba[4 * k + 2];
  }
  return rgb;
}

void write_rgb_png(const std::string& path, const std::uint8_t* rgba, int w, int h) {
  const std::vector<std::uint8_t> rgb = to_rgb(rgba, static_cast<std::size_t>(w) * h);
  const std::string tmp = path + ".tmp";
  if (!stbi_write_png(tmp.c_str(), w, h, 3, rgb.data(), w * 3)) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
}

}  // namespace

void write_png(const std::string& path, const Image& img) { write_rgb_png(path, img.rgba.data(), img.width, img.height); }

PngDirectoryWriter::PngDirectoryWriter(std::string dir, int threads) : dir_(std::move(dir)), queue_(4) {
  stbi_write_png_compression_level = 6;  // a little faster than the default 8, files barely larger
  for (int k = 0; k < std::max(1, threads); ++k) threads_.emplace_back([this] { work(); });
}

PngDirectoryWriter::~PngDirectoryWriter() {
  queue_.close();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
}

std::string PngDirectoryWriter::frame_path(long k) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05ld.png", k);
  return (std::filesystem::path(dir_) / name).string();
}

void PngDirectoryWriter::work() {
  while (auto f = queue_.pop()) {
    try {
      write_rgb_png(frame_path(f->index), f->rgba.data(), width_, height_);
    } catch (const std::exception& e) {
      std::lock_guard lock(error_m_);
      if (error_.empty()) error_ = e.what();
    }
  }
}

void PngDirectoryWriter::push(const Image& frame) {
  {
    std::lock_guard lock(error_m_);
    if (!error_.empty()) throw std::runtime_error(error_);
  }
  if (pushed_ == 0) {  // all frames have one size; set before the first frame is queued
    width_ = frame.width;
    height_ = frame.height;
  }
  queue_.push({pushed_++, frame.rgba});
}

void PngDirectoryWriter::finish() {
  if (finished_) return;
  finished_ = true;
  queue_.close();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  std::lock_guard lock(error_m_);
  if (!error_.empty()) throw std::runtime_error(error_);
}

void PngDirectoryWriter::discard() {
  queue_.close();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  for (long k = 0; k < pushed_; ++k) std::remove(frame_path(k).c_str());
}

}  // namespace hw
