#pragma once
// Outputs are written to a temporary file beside the target and renamed into place, so that an
// error (or a crash, or a full disk) part-way through never leaves a truncated summary, model,
// overlay or report behind and never destroys the previous good copy. A command that writes
// several files checks every output location before any work (checkOutputFile), then stages them
// all (StagedFiles) and renames them only once every one has been written, so that a failure
// leaves every earlier file untouched. (Used by `twin run` and `twin calibrate`.)
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace twin {

/// Writes `content` to `path` atomically (temp file in the same folder + rename).
/// Throws twin::InputError naming `path` when the folder cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);
void writeBytesAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

/// Checks, without touching any existing file, that a file can be written at `path`: the path is
/// not a folder, its folder exists and is a folder, and a file can be created in it (a probe file
/// is created and removed). `option` (e.g. "--out") is named in the InputError as the field.
void checkOutputFile(const std::string& path, const std::string& option);

/// Checks that `path` is a folder files can be created in, or does not exist yet and its parent
/// folder exists (it is then created when written). InputError naming `option` otherwise.
void checkOutputFolder(const std::string& path, const std::string& option);

/// Files written to temporaries first and renamed into place together by commit(). Temporaries
/// not committed (an error on the way) are removed by the destructor; the targets stay as they were.
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  /// Writes the temporary beside `path` now; InputError naming `path` when it cannot.
  void stage(const std::string& path, const std::string& content);
  void stage(const std::string& path, const std::vector<std::uint8_t>& bytes);
  /// Renames every temporary into place, in the order staged.
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  ///< (temporary, target)
};

}  // namespace twin
