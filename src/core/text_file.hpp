#pragma once
/// \file Reading a whole input file (scenario, map, sweep, fragment, run JSON) with one-line located errors.
#include <string>

namespace hw {

/// The whole content of the file at `path`, byte for byte. `what` names the kind of file in messages (e.g.
/// "scenario file"). Throws InputError "PATH: no such WHAT" when nothing exists at `path`,
/// "PATH: is a directory, not a WHAT" for a directory, "PATH: cannot read WHAT" when it cannot be opened.
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace hw
