#include "core/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace twin {

std::string readTextFile(const std::string& path, const std::string& what) {
  // An ifstream opens a folder and reads nothing from it, which would read as an empty file.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder; expected " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file (expected " + what + "; does it exist and is it readable?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace twin
