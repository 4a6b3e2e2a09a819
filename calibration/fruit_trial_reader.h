#pragma once
// Reader of the fruit-squeeze data (../shared/data/fruit-squeeze, see its README): trials.csv
// (file,fruit,split,rupture_force_N,samples) and one CSV per trial (t_s,force_N,goal_force_N,
// position_mm). Position increases as the fingers close, so it maps directly to closure_mm.
#include <string>
#include <vector>

#include "calibration/squeeze_trial.h"

namespace twin::calibration {

struct FruitTrialIndexEntry {
  std::string file;  ///< relative to the fruit-squeeze folder
  std::string fruit;
  std::string split;
  double rupture_force_N = 0;
  long samples = 0;
  int line = 0;  ///< line in trials.csv (for errors)
};

/// The fruits of the fruit-squeeze data set: banana, kiwi, mango. Only for these are the pads
/// (compliance_model.h) and the assumed size (contact_geometry.h) known; any other name is an error.
bool isFruitSqueezeFruit(const std::string& name);
extern const char* const kFruitSqueezeFruitNames;  ///< "banana, kiwi or mango", for messages

/// Reads trials.csv. Errors name the line, the column and what was expected.
std::vector<FruitTrialIndexEntry> readFruitTrialIndex(const std::string& trials_csv_path);

/// Reads one per-trial CSV. `fruit` selects the fingertip compliance (see compliance_model.h).
SqueezeTrial readFruitSqueezeTrial(const std::string& path, const std::string& fruit);

/// Reads every trial listed in <dir>/trials.csv, with labels; checks each file's sample count
/// against the index. `only_fruit` (if not empty) keeps one fruit.
std::vector<SqueezeTrial> loadFruitSqueezeDataset(const std::string& dir, const std::string& only_fruit = "");

}  // namespace twin::calibration
