// `highways render` and `highways run --snapshot` end to end: frame counts (ffprobe), PNG frames, highway maps,
// and bad input (exit 2, one line, nothing written).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/app/cli_util.hpp"

namespace hw {
namespace {

namespace fs = std::filesystem;
using test::highways;

constexpr const char* kTiny = R"(grid: {size: 10, wrap: true}
vehicles:
  list:
    - {start: [1, 1], heading: H, targets: [[5, 1]]}
    - {start: [5, 5], heading: V}
    - {start: [8, 2], heading: V}
duration: 4
)";

std::string sh(const fs::path& p) {
  std::string q(1, '\'');
  q.append(p.string());
  q.push_back('\'');
  return q;
}

/// Frames in an MP4 counted by decoding (ffprobe -count_frames); -1 on failure.
long probe_frames(const fs::path& mp4) {
  const std::string cmd = "ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames "
                          "-of csv=p=0 " + sh(mp4) + " 2>/dev/null";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return -1;
  long n = -1;
  if (std::fscanf(p, "%ld", &n) != 1) n = -1;
  ::pclose(p);
  return n;
}

/// Width and height from a PNG header.
std::pair<int, int> png_size(const fs::path& p) {
  const std::string s = test::slurp(p);
  if (s.size() < 24 || s.substr(1, 3) != "PNG") return {-1, -1};
  auto be = [&](int o) {
    return (static_cast<unsigned char>(s[o]) << 24) | (static_cast<unsigned char>(s[o + 1]) << 16) |
           (static_cast<unsigned char>(s[o + 2]) << 8) | static_cast<unsigned char>(s[o + 3]);
  };
  return {be(16), be(20)};
}

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    scen_ = dir_ / "tiny.yaml";
    test::write(scen_, kTiny);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_, scen_;
};

TEST_F(RenderCli, Mp4HasOneFrameEverySpeedOverFpsSeconds) {
  const fs::path mp4 = dir_ / "a.mp4";
  auto r = highways("render " + sh(scen_) + " --out " + sh(mp4) + " --to 2 --fps 12 --size 128 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(probe_frames(mp4), 24);
  EXPECT_FALSE(fs::exists(dir_ / "a.mp4.part"));
  const fs::path fast = dir_ / "fast.mp4";
  r = highways("render " + sh(scen_) + " --out " + sh(fast) + " --from 1 --to 3 --fps 10 --speed 2 --size 96 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(probe_frames(fast), 10);
}

TEST_F(RenderCli, DirectoryOutputWritesNumberedPngFrames) {
  const fs::path out = dir_ / "frames";
  auto r = highways("render " + sh(scen_) + " --out " + sh(out) + " --to 0.5 --fps 10 --size 64 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  int n = 0;
  for (const auto& e : fs::directory_iterator(out)) n += e.path().extension() == ".png";
  EXPECT_EQ(n, 5);
  EXPECT_EQ(png_size(out / "frame_00004.png"), std::make_pair(64, 64));
}

TEST_F(RenderCli, HighwayMapAndSeries) {
  const fs::path map = dir_ / "h.png", series = dir_ / "series";
  auto r = highways("render " + sh(scen_) + " --highways " + sh(map) + " --highways-series " + sh(series) +
                    " --window 1 --size 128 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(png_size(map), std::make_pair(128, 128));
  EXPECT_NE(r.out.find("one-wayness"), std::string::npos);
  for (int k = 0; k < 4; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "highways_%03d.png", k);
    EXPECT_TRUE(fs::exists(series / name)) << name;
  }
  EXPECT_FALSE(fs::exists(series / "highways_004.png"));
}

TEST_F(RenderCli, BadSizeIsOneLineExitTwoAndNoOutput) {
  for (const char* size : {"101", "0", "100000", "-4"}) {
    const fs::path mp4 = dir_ / "bad.mp4";
    auto r = highways("render " + sh(scen_) + " --out " + sh(mp4) + " --size " + size + " --to 1 --quiet");
    EXPECT_EQ(r.code, 2) << size << ": " << r.err;
    EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(mp4));
  }
}

TEST_F(RenderCli, UnwritableOutIsExitTwoAndNoOutput) {
  auto r = highways("render " + sh(scen_) + " --out " + sh(dir_ / "missing" / "x.mp4") + " --to 1 --quiet");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  test::write(dir_ / "file", "x");
  r = highways("render " + sh(scen_) + " --out " + sh(dir_ / "file") + " --to 1 --quiet");  // not a directory
  EXPECT_EQ(r.code, 2) << r.err;
  r = highways("render " + sh(scen_) + " --to 1 --quiet");  // nothing to write
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

TEST_F(RenderCli, MissingFfmpegIsAClearError) {
  const fs::path mp4 = dir_ / "a.mp4", empty = dir_ / "emptybin";
  fs::create_directories(empty);
  const std::string cmd = "PATH=" + sh(empty) + " " + std::string(HIGHWAYS_BINARY) + " render " + sh(scen_) +
                          " --out " + sh(mp4) + " --to 1 --quiet 2>" + sh(dir_ / "err") + " >/dev/null";
  const int st = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(st), 2);
  EXPECT_NE(test::slurp(dir_ / "err").find("ffmpeg not found"), std::string::npos) << test::slurp(dir_ / "err");
  EXPECT_FALSE(fs::exists(mp4));
}

TEST_F(RenderCli, RunSnapshotWritesAPngAtTheRequestedTime) {
  const fs::path png = dir_ / "snap.png";
  auto r = highways("run " + sh(scen_) + " --snapshot " + sh(png) + " --at 1.5 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(png_size(png), std::make_pair(1024, 1024));
  r = highways("run " + sh(scen_) + " --snapshot " + sh(dir_ / "late.png") + " --at 99 --quiet");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "late.png"));
}

}  // namespace
}  // namespace hw
