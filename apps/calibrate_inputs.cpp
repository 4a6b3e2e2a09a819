#include "apps/calibrate_inputs.h"

#ifdef TWIN_HAVE_CALIBRATION

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "calibration/csv_table.h"
#include "calibration/data_location.h"
#include "calibration/fruit_trial_reader.h"
#include "calibration/trial_log_format.h"
#include "core/error.h"

namespace twin::calibrate_cli {

namespace cal = twin::calibration;
namespace fs = std::filesystem;

namespace {

/// Where the data folder came from, named as the field of the error (empty: the compiled-in default).
std::string dataDirSource(const CalibrateArgs& a) {
  if (!a.data_dir.empty()) return "--data";
  if (const char* env = std::getenv("TWIN_DATA_DIR"); env != nullptr && *env != '\0') return "TWIN_DATA_DIR";
  return "";
}

[[noreturn]] void failNoData(const CalibrateArgs& a) {
  const std::string root = cal::resolveDataDir(a.data_dir);
  const std::string source = dataDirSource(a);
  const std::string hint = "; pass --data DIR or set TWIN_DATA_DIR (default: the compiled-in " +
                           cal::compiledDefaultDataDir() + ")";
  std::error_code ec;
  if (!fs::exists(root, ec))
    throw InputError(root, source, "the data folder does not exist; expected a folder holding fruit-squeeze/trials.csv" + hint);
  if (!fs::is_directory(root, ec))
    throw InputError(root, source, "is a plain file, not a folder; expected the data folder holding fruit-squeeze/trials.csv" + hint);
  throw InputError(root, source, "no fruit-squeeze/trials.csv here (nor a trials.csv in the folder itself)" + hint);
}

}  // namespace

LoadedData loadData(const CalibrateArgs& a) {
  LoadedData d;
  const auto fruit = cal::findFruitSqueezeDir(a.data_dir);
  if (!fruit) failNoData(a);
  d.fruit_dir = *fruit;
  d.trials = cal::loadFruitSqueezeDataset(*fruit);
  for (const std::string& f : a.extra_trials) {
    // Twin-recorded or rig-exported trials join the real ones through the same reader/fit path.
    cal::SqueezeTrial t = cal::readAnyTrialFile(f, "");
    if (t.format == "fruit-squeeze")
      throw InputError(f, "format", "expected a '# format: twin-trial-v1' or 'rig-export-v1' line (the category comes from it)");
    if (!t.rupture_force_N) throw InputError(f, "rupture_force_N", "a training trial needs a rupture label");
    d.trials.push_back(std::move(t));
  }
  if (const auto sil = cal::findSiliconeTensileDir(a.data_dir)) d.curves = cal::loadTensileCurves(*sil);
  return d;
}

std::map<std::string, double> untilForces(const CalibrateArgs& a, const std::vector<cal::SqueezeTrial>& trials) {
  std::map<std::string, double> lowest;
  for (const auto& t : trials) {
    if (!t.rupture_force_N) continue;
    auto it = lowest.find(t.category);
    if (it == lowest.end() || *t.rupture_force_N < it->second) lowest[t.category] = *t.rupture_force_N;
  }
  std::map<std::string, double> out;
  for (const auto& [c, low] : lowest) out[c] = std::max(0.5, std::ceil(low / 0.5 - 1.0) * 0.5);
  std::stringstream ss(a.until_force_list);
  std::set<std::string> given;
  std::string item;
  std::string known;
  for (const auto& [c, f] : out) known += (known.empty() ? "" : ", ") + c;
  while (std::getline(ss, item, ',')) {
    item = cal::trim(item);  // "kiwi=5, mango=3" as typed: the spaces are not part of the names
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--until-force", item, "expected NAME=FORCE_N, e.g. kiwi=1.0");
    const std::string name = cal::trim(item.substr(0, eq)), text = cal::trim(item.substr(eq + 1));
    if (name.empty())
      throw InputError("--until-force", item, "expected NAME=FORCE_N with a category name before '=', e.g. kiwi=1.0");
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || !(v >= 0.01 && v <= 1e4))
      throw InputError("--until-force", name, "expected a force in [0.01, 10000] N, found " + textForMessage(text));
    if (!out.count(name))
      throw InputError("--until-force", name, "no trials of this category in the data; expected one of " + known);
    if (!given.insert(name).second)
      throw InputError("--until-force", name, "given twice; expected each category once, e.g. kiwi=1,banana=4.5");
    out[name] = v;
  }
  return out;
}

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal();
}

}  // namespace twin::calibrate_cli

#endif  // TWIN_HAVE_CALIBRATION
