#include "calibration/fruit_trial_reader.h"

#include <cmath>
#include <filesystem>

#include "calibration/csv_table.h"
#include "calibration/squeeze_column_ranges.h"
#include "core/error.h"

namespace twin::calibration {

const char* const kFruitSqueezeFruitNames = "banana, kiwi or mango";

bool isFruitSqueezeFruit(const std::string& name) { return name == "banana" || name == "kiwi" || name == "mango"; }

std::vector<FruitTrialIndexEntry> readFruitTrialIndex(const std::string& path) {
  const TextTable table = readTextCsv(path);
  const std::vector<std::string> required = {"file", "fruit", "split", "rupture_force_N", "samples"};
  // Reuse the numeric checker for the two numeric columns; text columns only need to exist.
  for (const char* name : {"file", "fruit", "split"}) {
    if (table.columnIndex(name) < 0) {
      throw InputError(path, name, "line " + std::to_string(table.header_line) + ": missing required column '" + std::string(name) +
                                       "'; expected columns file,fruit,split,rupture_force_N,samples");
    }
  }
  const NumericTable numbers = toNumericTable(table, {"rupture_force_N", "samples"});
  const int file_col = table.columnIndex("file"), fruit_col = table.columnIndex("fruit"),
            split_col = table.columnIndex("split"), samples_col = table.columnIndex("samples");
  std::vector<FruitTrialIndexEntry> entries;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    FruitTrialIndexEntry e;
    e.line = table.line_of_row[r];
    e.file = table.rows[r][file_col];
    e.fruit = table.rows[r][fruit_col];
    e.split = table.rows[r][split_col];
    e.rupture_force_N = numbers.column("rupture_force_N")[r];
    const double samples = numbers.column("samples")[r];
    if (samples < 1 || samples != std::floor(samples)) {
      throw InputError(path, "samples", "line " + std::to_string(e.line) + ", column " + std::to_string(samples_col + 1) +
                                            ": expected a positive whole number, found " +
                                                textForMessage(table.rows[r][samples_col]));
    }
    e.samples = static_cast<long>(samples);
    if (e.file.empty() || e.fruit.empty()) {
      throw InputError(path, e.file.empty() ? "file" : "fruit",
                       "line " + std::to_string(e.line) + ": expected a non-empty name");
    }
    if (!isFruitSqueezeFruit(e.fruit)) {
      throw InputError(path, "fruit", "line " + std::to_string(e.line) + ", column " + std::to_string(fruit_col + 1) +
                                          ": unknown fruit '" + e.fruit + "'; expected " + kFruitSqueezeFruitNames +
                                          " (the fruits whose pads and size this data set declares)");
    }
    if (e.rupture_force_N <= 0) {
      throw InputError(path, "rupture_force_N", "line " + std::to_string(e.line) + ": expected a positive force, found " +
                                                    table.rows[r][table.columnIndex("rupture_force_N")]);
    }
    entries.push_back(e);
  }
  return entries;
}

SqueezeTrial readFruitSqueezeTrial(const std::string& path, const std::string& fruit) {
  const NumericTable table = toNumericTable(readTextCsv(path), {"t_s", "force_N", "position_mm"}, {"goal_force_N"});
  requirePlausibleSqueezeColumns(table);
  SqueezeTrial trial;
  trial.file = path;
  trial.category = fruit;
  trial.format = "fruit-squeeze";
  trial.t_s = table.column("t_s");
  trial.force_N = table.column("force_N");
  trial.closure_mm = table.column("position_mm");
  if (table.has("goal_force_N")) trial.goal_force_N = table.column("goal_force_N");
  trial.fingertip = fruitSqueezeFingertip(fruit);
  for (std::size_t i = 1; i < trial.t_s.size(); ++i) {
    if (trial.t_s[i] < trial.t_s[i - 1]) {
      throw InputError(path, "t_s", "line " + std::to_string(table.line_of_row[i]) +
                                        ": expected non-decreasing time, found " + std::to_string(trial.t_s[i]) +
                                        " after " + std::to_string(trial.t_s[i - 1]));
    }
  }
  return trial;
}

std::vector<SqueezeTrial> loadFruitSqueezeDataset(const std::string& dir, const std::string& only_fruit) {
  namespace fs = std::filesystem;
  const std::string index_path = (fs::path(dir) / "trials.csv").string();
  std::vector<SqueezeTrial> trials;
  for (const FruitTrialIndexEntry& e : readFruitTrialIndex(index_path)) {
    if (!only_fruit.empty() && e.fruit != only_fruit) continue;
    SqueezeTrial t = readFruitSqueezeTrial((fs::path(dir) / e.file).string(), e.fruit);
    if (static_cast<long>(t.size()) != e.samples) {
      throw InputError(index_path, "samples", "line " + std::to_string(e.line) + ": says " + std::to_string(e.samples) +
                                                  " samples for " + e.file + ", but the file has " +
                                                  std::to_string(t.size()));
    }
    t.rupture_force_N = e.rupture_force_N;
    t.outcome = "ruptured";
    trials.push_back(std::move(t));
  }
  if (trials.empty()) {
    throw InputError(index_path, "fruit", only_fruit.empty() ? "no trials listed" : "no trials of fruit '" + only_fruit + "'");
  }
  return trials;
}

}  // namespace twin::calibration
