#pragma once
/// \file Errors in user input (scenario files, command-line overrides), located by file, line and column.
#include <stdexcept>
#include <string>

namespace hw {

/// An error in user input; what() reads "FILE:LINE:COL: message" (1-based line and column).
class InputError : public std::runtime_error {
 public:
  /// An error at a place in a file; line/col <= 0 leaves them out.
  InputError(const std::string& file, int line, int col, const std::string& message)
      : std::runtime_error(format(file, line, col, message)), file_(file), line_(line), col_(col) {}
  /// File the error is in.
  const std::string& file() const { return file_; }
  /// 1-based line (0 when unknown).
  int line() const { return line_; }
  /// 1-based column (0 when unknown).
  int col() const { return col_; }

 private:
  static std::string format(const std::string& file, int line, int col, const std::string& message);
  std::string file_;
  int line_;
  int col_;
};

}  // namespace hw
