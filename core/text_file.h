#pragma once
// Reading a whole input file (scenario, catalog, overlay, URDF, annotations, trial log) with the
// same errors everywhere: a folder is called a folder, and a missing or unreadable file says so,
// instead of the parser later reporting an empty document.
#include <string>

namespace twin {

/// The bytes of the file at `path`. `what` names what it should be, in errors ("a YAML file",
/// "the URDF file"). Throws InputError naming `path` when it is a folder or cannot be opened.
std::string readTextFile(const std::string& path, const std::string& what);

}  // namespace twin
