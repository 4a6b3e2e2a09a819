#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/error.h"

namespace twin {
namespace {

namespace fs = std::filesystem;

/// The pid in the name keeps two concurrent writers from sharing one temp file.
std::string temporaryFor(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

fs::path folderOf(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

/// InputError unless `folder` is an existing folder; says whether it is missing or a plain file
/// (of the folder itself or of the nearest part of its path that exists).
void requireFolder(const fs::path& folder, const std::string& path, const std::string& field) {
  std::error_code ec;
  if (fs::is_directory(folder, ec)) return;
  fs::path existing = folder;
  while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.has_parent_path() ? existing.parent_path() : fs::path();
  if (!existing.empty() && !fs::is_directory(existing, ec)) {
    throw InputError(path, field, "cannot write: '" + existing.string() + "' is not a folder (it is a plain file); expected " +
                                      "an existing folder to write into");
  }
  throw InputError(path, field, "cannot write: folder '" + folder.string() + "' does not exist; expected an existing folder");
}

/// Writes the temporary of `path`; InputError (and nothing left behind) when it cannot.
std::string writeTemporary(const std::string& path, const char* data, std::size_t size) {
  requireFolder(folderOf(path), path, "");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "", "cannot write: this is a folder; expected a file path");
  const std::string temp = temporaryFor(path);
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "", std::string("cannot create temporary file: ") + std::strerror(errno));
  out.write(data, static_cast<std::streamsize>(size));
  out.flush();
  if (!out) {
    out.close();
    std::remove(temp.c_str());
    throw InputError(path, "", "write failed (disk full?)");
  }
  return temp;
}

void renameIntoPlace(const std::string& temp, const std::string& path) {
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw InputError(path, "", "cannot rename temporary file into place: " + ec.message());
  }
}

void probeFolder(const fs::path& folder, const std::string& path, const std::string& field) {
  const std::string probe = temporaryFor((folder / ".twin-write-check").string());
  {
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(path, field, "cannot write: cannot create a file in folder '" + folder.string() +
                                        "': " + std::strerror(errno));
    }
  }
  std::remove(probe.c_str());
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
  renameIntoPlace(writeTemporary(path, content.data(), content.size()), path);
}

void writeBytesAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  renameIntoPlace(writeTemporary(path, reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

void checkOutputFile(const std::string& path, const std::string& option) {
  if (path.empty()) throw InputError("", option, "expected the path of a file to write, found an empty one");
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError(path, option, "cannot write: this is a folder; expected the path of a file (an earlier file "
                                   "there is replaced, a folder is not)");
  }
  const fs::path folder = folderOf(path);
  requireFolder(folder, path, option);
  probeFolder(folder, path, option);
}

void checkOutputFolder(const std::string& path, const std::string& option) {
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec))
      throw InputError(path, option, "cannot write: this is a plain file; expected a folder (or none, to be created)");
    probeFolder(path, path, option);
    return;
  }
  requireFolder(folderOf(path), path, option);
  probeFolder(folderOf(path), path, option);
}

StagedFiles::~StagedFiles() {
  for (const auto& [temp, target] : staged_) std::remove(temp.c_str());
}

void StagedFiles::stage(const std::string& path, const std::string& content) {
  for (const auto& [temp, target] : staged_)
    if (target == path) throw InputError(path, "", "named as two outputs of one command; expected different files");
  staged_.emplace_back(writeTemporary(path, content.data(), content.size()), path);
}

void StagedFiles::stage(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  stage(path, std::string(bytes.begin(), bytes.end()));
}

void StagedFiles::commit() {
  // Every temporary exists and every folder was writable: a rename within a folder does not fail
  // for want of space, so the set is replaced together in all but a crash between two renames.
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    renameIntoPlace(staged_[i].first, staged_[i].second);
    staged_[i].first.clear();
  }
  staged_.clear();
}

}  // namespace twin
