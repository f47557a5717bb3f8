#include "src/core/input_error.hpp"

#include <sstream>

namespace hw {

std::string InputError::format(const std::string& file, int line, int col, const std::string& message) {
  std::ostringstream os;
  os << file;
  if (line > 0) os << ":" << line << ":" << (col > 0 ? col : 1);
  os << ": " << message;
  return os.str();
}

}  // namespace hw
