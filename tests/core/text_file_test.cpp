// Reading whole input files (src/core/text_file.*): content byte for byte, one-line errors naming the path.
#include "src/core/text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "src/core/input_error.hpp"

namespace hw {
namespace {

namespace fs = std::filesystem;

/// A fresh empty directory under the temp folder.
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hw_text_file_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string error_of(const std::string& path, const std::string& what) {
  try {
    read_text_file(path, what);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return {};
}

}  // namespace

TEST(TextFile, ReadsTheWholeFileByteForByte) {
  const fs::path d = fresh_dir("read");
  const std::string text = std::string("a: 1\r\nb: \xff\n", 12) + std::string(1, '\0') + "tail";
  std::ofstream(d / "f.yaml", std::ios::binary) << text;
  EXPECT_EQ(read_text_file((d / "f.yaml").string(), "scenario file"), text);
  std::ofstream(d / "empty.yaml", std::ios::binary);
  EXPECT_EQ(read_text_file((d / "empty.yaml").string(), "scenario file"), "");
  fs::remove_all(d);
}

TEST(TextFile, AMissingFileIsOneClearLine) {
  const fs::path d = fresh_dir("missing");
  const std::string path = (d / "nope.yaml").string();
  EXPECT_EQ(error_of(path, "scenario file"), path + ": no such scenario file");
  fs::remove_all(d);
}

TEST(TextFile, ADirectoryIsNotAFile) {
  const fs::path d = fresh_dir("dir");
  EXPECT_EQ(error_of(d.string(), "map file"), d.string() + ": is a directory, not a map file");
  fs::remove_all(d);
}

}  // namespace hw
