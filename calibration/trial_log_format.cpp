#include "calibration/trial_log_format.h"

#include <cstdio>
#include <sstream>
#include <utility>

#include "core/atomic_file.h"
#include "calibration/csv_table.h"
#include "calibration/fruit_trial_reader.h"
#include "calibration/squeeze_column_ranges.h"
#include "core/error.h"

namespace twin::calibration {
namespace {

const std::vector<std::string> kFtColumns = {"ft_fx_N", "ft_fy_N", "ft_fz_N", "ft_tx_Nm", "ft_ty_Nm", "ft_tz_Nm"};

std::string where(const NumericTable& t, const std::string& key) {
  auto it = t.metadata_line.find(key);
  return it == t.metadata_line.end() ? std::string("header") : "line " + std::to_string(it->second);
}

double metaNumber(const NumericTable& t, const std::string& key, double fallback) {
  auto it = t.metadata.find(key);
  if (it == t.metadata.end()) return fallback;
  return parseNumberCell(t.file, t.metadata_line.at(key), 0, key, it->second);
}

void requireFormat(const NumericTable& t, const std::string& expected) {
  auto it = t.metadata.find("format");
  if (it == t.metadata.end()) throw InputError(t.file, "format", "expected a line '# format: " + expected + "' before the header");
  if (it->second != expected)
    throw InputError(t.file, "format",
                     where(t, "format") + ": expected '" + expected + "', found " + textForMessage(it->second));
}

/// Metadata shared by both formats: category, outcome, rupture force, pad compliance.
void readCommonMetadata(const NumericTable& t, SqueezeTrial& trial) {
  auto cat = t.metadata.find("category");
  if (cat == t.metadata.end() || cat->second.empty())
    throw InputError(t.file, "category", "expected a line '# category: NAME' (e.g. kiwi) before the header");
  trial.category = cat->second;
  auto out = t.metadata.find("outcome");
  if (out != t.metadata.end()) {
    if (out->second != "ruptured" && out->second != "intact" && out->second != "unknown")
      throw InputError(t.file, "outcome",
                       where(t, "outcome") + ": expected ruptured, intact or unknown, found " + textForMessage(out->second));
    trial.outcome = out->second;
  }
  if (t.metadata.count("rupture_force_N")) {
    trial.rupture_force_N = metaNumber(t, "rupture_force_N", 0);
    const double f = *trial.rupture_force_N;
    if (!(f > 0 && f <= 1e4))
      throw InputError(t.file, "rupture_force_N",
                       where(t, "rupture_force_N") + ": expected a force in (0, 10000] N, found " + numberForMessage(f));
  }
  if (trial.outcome == "ruptured" && !trial.rupture_force_N)
    throw InputError(t.file, "rupture_force_N", "outcome is 'ruptured', so a '# rupture_force_N: F' line is expected");
  trial.fingertip.a_N_per_mm2 = metaNumber(t, "fingertip_a_N_per_mm2", 0);
  trial.fingertip.b_N_per_mm = metaNumber(t, "fingertip_b_N_per_mm", 0);
  // Non-negative, and below 1e4: the pads of the fruit data are 1.6-4.3 N/mm^2 and 2.4-4.4 N/mm.
  for (const auto& [key, v] : {std::pair<const char*, double>{"fingertip_a_N_per_mm2", trial.fingertip.a_N_per_mm2},
                               {"fingertip_b_N_per_mm", trial.fingertip.b_N_per_mm}})
    if (!(v >= 0 && v <= 1e4))
      throw InputError(t.file, key, where(t, key) + ": expected a pad coefficient in [0, 10000] (0, 0 = rigid pads), found " +
                                        numberForMessage(v));
  auto name = t.metadata.find("fingertip");
  trial.fingertip.name = name != t.metadata.end() ? name->second : (trial.fingertip.isRigid() ? "rigid" : "from log");
}

/// Aperture decreases as the pads close; closure is its decrease since the first sample.
std::vector<double> closureFromAperture(const std::vector<double>& aperture_mm) {
  std::vector<double> c(aperture_mm.size());
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = aperture_mm.front() - aperture_mm[i];
  return c;
}

void checkTime(const NumericTable& t, const std::vector<double>& time) {
  for (std::size_t i = 1; i < time.size(); ++i)
    if (time[i] < time[i - 1])
      throw InputError(t.file, "t_s", "line " + std::to_string(t.line_of_row[i]) + ": expected non-decreasing time");
}

}  // namespace

std::string formatTwinTrialLog(const TwinTrialRecord& r) {
  const std::size_t n = r.t_s.size();
  TWIN_DEMAND(r.wrench_ft.size() == n && r.gripper_aperture_mm.size() == n && r.gripper_force_N.size() == n &&
                  r.tactile_force_N.size() == n && (r.goal_force_N.empty() || r.goal_force_N.size() == n),
              "all TwinTrialRecord columns must have one value per sample");
  std::ostringstream out;
  out << "# format: twin-trial-v1\n# category: " << r.category << "\n# outcome: " << r.outcome << "\n";
  char buf[64];
  if (r.rupture_force_N) {
    std::snprintf(buf, sizeof buf, "%.6g", *r.rupture_force_N);
    out << "# rupture_force_N: " << buf << "\n";
  }
  out << "# fingertip: " << r.fingertip.name << "\n";
  std::snprintf(buf, sizeof buf, "%.9g", r.fingertip.a_N_per_mm2);
  out << "# fingertip_a_N_per_mm2: " << buf << "\n";
  std::snprintf(buf, sizeof buf, "%.9g", r.fingertip.b_N_per_mm);
  out << "# fingertip_b_N_per_mm: " << buf << "\n";
  if (r.seed) out << "# seed: " << *r.seed << "\n";
  out << "t_s";
  for (const auto& c : kFtColumns) out << "," << c;
  out << ",gripper_aperture_mm,gripper_force_N,tactile_force_N";
  if (!r.goal_force_N.empty()) out << ",goal_force_N";
  out << "\n";
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.6f", r.t_s[i]);
    out << buf;
    for (double w : r.wrench_ft[i]) {
      std::snprintf(buf, sizeof buf, ",%.6g", w);
      out << buf;
    }
    std::snprintf(buf, sizeof buf, ",%.6f,%.6f,%.6f", r.gripper_aperture_mm[i], r.gripper_force_N[i], r.tactile_force_N[i]);
    out << buf;
    if (!r.goal_force_N.empty()) {
      std::snprintf(buf, sizeof buf, ",%.6f", r.goal_force_N[i]);
      out << buf;
    }
    out << "\n";
  }
  return out.str();
}

void writeTwinTrialLog(const std::string& path, const TwinTrialRecord& record) {
  writeFileAtomically(path, formatTwinTrialLog(record));
}

SqueezeTrial parseTwinTrialLog(const std::string& text, const std::string& origin) {
  std::vector<std::string> required = {"t_s"};
  required.insert(required.end(), kFtColumns.begin(), kFtColumns.end());
  for (const char* c : {"gripper_aperture_mm", "gripper_force_N", "tactile_force_N"}) required.push_back(c);
  const NumericTable t = toNumericTable(parseTextCsv(text, origin), required, {"goal_force_N"});
  requireFormat(t, "twin-trial-v1");
  requirePlausibleSqueezeColumns(t);
  SqueezeTrial trial;
  trial.file = origin;
  trial.format = "twin-trial-v1";
  readCommonMetadata(t, trial);
  trial.t_s = t.column("t_s");
  checkTime(t, trial.t_s);
  trial.closure_mm = closureFromAperture(t.column("gripper_aperture_mm"));
  auto src = t.metadata.find("squeeze_force");
  const std::string source = src == t.metadata.end() ? "tactile" : src->second;
  if (source != "tactile" && source != "gripper")
    throw InputError(origin, "squeeze_force",
                     where(t, "squeeze_force") + ": expected tactile or gripper, found " + textForMessage(source));
  trial.force_N = t.column(source == "tactile" ? "tactile_force_N" : "gripper_force_N");
  if (t.has("goal_force_N")) trial.goal_force_N = t.column("goal_force_N");
  return trial;
}

SqueezeTrial parseRigExportLog(const std::string& text, const std::string& origin) {
  const NumericTable t = toNumericTable(parseTextCsv(text, origin), {"t_s", "gripper_aperture_mm"},
                                        {"gelsight_force_N", "gripper_force_N", "goal_force_N"});
  requireFormat(t, "rig-export-v1");
  requirePlausibleSqueezeColumns(t);
  SqueezeTrial trial;
  trial.file = origin;
  trial.format = "rig-export-v1";
  readCommonMetadata(t, trial);
  trial.t_s = t.column("t_s");
  checkTime(t, trial.t_s);
  trial.closure_mm = closureFromAperture(t.column("gripper_aperture_mm"));
  if (t.has("gelsight_force_N")) {
    trial.force_N = t.column("gelsight_force_N");
  } else if (t.has("gripper_force_N")) {
    trial.force_N = t.column("gripper_force_N");
  } else {
    throw InputError(origin, "gelsight_force_N", "missing squeeze force: expected a column gelsight_force_N or gripper_force_N");
  }
  if (t.has("goal_force_N")) trial.goal_force_N = t.column("goal_force_N");
  return trial;
}

SqueezeTrial readTwinTrialLog(const std::string& path) { return parseTwinTrialLog(readWholeFile(path), path); }
SqueezeTrial readRigExportLog(const std::string& path) { return parseRigExportLog(readWholeFile(path), path); }

SqueezeTrial readAnyTrialFile(const std::string& path, const std::string& category) {
  const std::string text = readWholeFile(path);
  const TextTable probe = parseTextCsv(text, path);
  auto it = probe.metadata.find("format");
  if (it != probe.metadata.end()) {
    if (it->second == "twin-trial-v1") return parseTwinTrialLog(text, path);
    if (it->second == "rig-export-v1") return parseRigExportLog(text, path);
    throw InputError(path, "format", "unknown format '" + it->second + "'; expected twin-trial-v1 or rig-export-v1");
  }
  // Only a fruit-squeeze file has no format line. A header with the twin's or the rig's columns is
  // one of theirs that lost its line: say so, rather than that it lacks the fruit-squeeze columns.
  for (const char* column : {"gripper_aperture_mm", "gelsight_force_N", "gripper_force_N", "tactile_force_N"}) {
    if (probe.columnIndex(column) < 0) continue;
    throw InputError(path, "format", "line " + std::to_string(probe.header_line) + ": the header has '" + column +
                                         "' but no '# format:' line comes before it; expected '# format: rig-export-v1' "
                                         "or '# format: twin-trial-v1' (a fruit-squeeze file has t_s,force_N,"
                                         "goal_force_N,position_mm)");
  }
  if (!category.empty() && !isFruitSqueezeFruit(category)) {
    throw InputError(path, "category", "a fruit-squeeze file (no '# format:' line) is read with the pads of its fruit; "
                                       "expected " + std::string(kFruitSqueezeFruitNames) + ", found " +
                                       textForMessage(category));
  }
  return readFruitSqueezeTrial(path, category);
}

}  // namespace twin::calibration
