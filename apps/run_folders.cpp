#include "apps/run_folders.h"

#include <algorithm>
#include <iostream>

#include "core/error.h"

namespace twin {
namespace {

namespace fs = std::filesystem;

fs::path normalised(const fs::path& p) {
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

// The number of path components of `folder` that hold `path` (0 when it is not inside it).
std::size_t depthHolding(const fs::path& path, const std::string& folder) {
  if (folder.empty()) return 0;
  const fs::path f = normalised(folder), rel = normalised(path).lexically_relative(f);
  if (rel.empty() || *rel.begin() == "..") return 0;
  return static_cast<std::size_t>(std::distance(f.begin(), f.end()));
}

}  // namespace

std::string folderAsPath(const std::string& folder) {
  const fs::path p(folder);
  if (std::none_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; }))
    return p.lexically_normal().string();
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? p.lexically_normal().string() : resolved.string();
}

void checkNotDangling(const std::string& folder, const std::string& option) {
  fs::path p(folder);
  if (!p.empty() && p.filename().empty()) p = p.parent_path();  // a trailing '/' would follow the link
  // The folder or any folder on its way to it (--out lk/dang/x): the first that exists ends it.
  std::error_code ec;
  for (; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    if (!fs::is_symlink(fs::symlink_status(p, ec))) continue;
    throw InputError("command line", option,
                     "'" + p.string() + "'" + (p.string() == folder ? "" : " (on the way to '" + folder + "')") +
                         " is a symbolic link to " + textForMessage(fs::read_symlink(p, ec).string()) +
                         ", which does not exist; make that folder or choose another " + option);
  }
}

FolderToMake folderToMake(const std::string& folder) {
  FolderToMake m;
  fs::path p = normalised(folder);
  if (!p.empty() && p.filename().empty()) p = p.parent_path();  // a trailing '/'
  std::error_code ec;
  if (fs::exists(p, ec)) return m;
  m.leaf = m.top = p;
  for (fs::path parent = p.parent_path(); !parent.empty() && parent != parent.root_path() && !fs::exists(parent, ec);
       parent = parent.parent_path())
    m.top = parent;
  return m;
}

void removeIfLeftEmpty(const FolderToMake& made) {
  if (made.empty()) return;
  std::error_code ec;
  for (fs::path p = made.leaf;; p = p.parent_path()) {
    if (fs::is_directory(p, ec) && fs::is_empty(p, ec)) fs::remove(p, ec);
    if (p == made.top || p.empty() || p == p.root_path()) break;
  }
}

std::string optionOfFolder(const fs::path& path, const std::string& out_dir, const std::string& dump_dir) {
  const std::size_t out = depthHolding(path, out_dir), dump = depthHolding(path, dump_dir);
  if (out == dump) return "another --out or --dump";
  return out > dump ? "another --out" : "another --dump";
}

void warnAboutEarlierDump(const std::string& dump_dir) {
  std::size_t images = 0;
  for (const char* sub : {"", "camera", "tactile"}) {  // "": the contact sheet and depth preview
    std::error_code ec;
    for (fs::directory_iterator it(fs::path(dump_dir) / sub, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".png") ++images;
  }
  if (images > 0)
    std::cerr << "twin run: warning: " << dump_dir << " already holds " << images << (images == 1 ? " image" : " images")
              << " of an earlier dump; images of the same name are overwritten and the others stay (a depth "
                 "preview too, where this run films nothing), and its CSVs are replaced when this run ends (if it "
                 "is interrupted, its own are *.interrupted.csv, and the earlier CSVs then list frames it may have "
                 "overwritten; dump into an empty folder for one episode alone)"
              << std::endl;
}

}  // namespace twin
