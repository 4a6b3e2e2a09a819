#pragma once
// The folders `twin run` writes into (--out, --dump): which of them this run makes, so that a run
// that fails takes away what it made and left empty (never anything it found there), and which
// option named a folder that cannot be written.
#include <filesystem>
#include <string>

namespace twin {

/// An --out or --dump folder as the system will find it: "o/x/../d" written as o/d (else
/// create_directories makes o/x on its way there, and a failed run could not take it away), but
/// a ".." after a symbolic link taken where the system takes it, beside the link's target ("L/../x"
/// is not the x beside L), by resolving the part that exists. Without "..", as written.
std::string folderAsPath(const std::string& folder);

/// InputError naming `option` when `folder` is a symbolic link to nothing (creating it fails with
/// a bare "File exists").
void checkNotDangling(const std::string& folder, const std::string& option);

/// A folder a run is about to create: `leaf` itself and `top`, the outermost of its parents that
/// did not exist either (--dump a/b/c with only a there: top is a/b). Empty when it exists already.
struct FolderToMake {
  std::filesystem::path leaf, top;
  bool empty() const { return leaf.empty(); }
};

/// What creating `folder` (as given on the command line) would make; absolute and normalised, so
/// that removing another folder first ("o/../d" after "o") does not change what it names.
FolderToMake folderToMake(const std::string& folder);

/// Removes the folders `made` created that are empty now, from its leaf up to its top.
void removeIfLeftEmpty(const FolderToMake& made);

/// "--out", "--dump", or both, for a folder error at `path`: the option whose folder holds it, the
/// deeper one where both do (--dump inside --out).
std::string optionOfFolder(const std::filesystem::path& path, const std::string& out_dir, const std::string& dump_dir);

/// Images already in a dump folder stay where this run writes none of the same name, so a folder
/// reused for a shorter episode mixes two runs: says so on stderr (nothing is deleted). Called once
/// the folder is locked, so that a second run never counts the images of the one writing.
void warnAboutEarlierDump(const std::string& dump_dir);

}  // namespace twin
