#include "src/core/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/core/input_error.hpp"

namespace hw {

std::string read_text_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, 0, 0, "is a directory, not a " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (!fs::exists(path, ec)) throw InputError(path, 0, 0, "no such " + what);
    throw InputError(path, 0, 0, "cannot read " + what);
  }
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace hw
