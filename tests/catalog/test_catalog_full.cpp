// The whole catalog through the squeeze-and-lift (label `catalog`; 25-40 min on this 2-core
// machine, so not part of the everyday run: `ctest -L catalog`). Every category must simulate
// stably (no NaN, no runaway energy, no escaped nodes) and report a damage verdict by rule and
// margin; whether it is lifted is recorded, not required (some categories are wider than the
// gripper's 85 mm stroke or heavier than its friction can carry at the automatic grip force).
#include <gtest/gtest.h>

#include "../scenario/catalog_trial.h"
#include "sim/object_catalog.h"

using namespace twin;

namespace {
std::vector<std::string> categoryNames() {
  std::vector<std::string> names;
  for (const auto& c : loadObjectCatalog(defaultCatalogPath()).categories) names.push_back(c.name);
  return names;
}
}  // namespace

class CatalogFull : public ::testing::TestWithParam<std::string> {};

TEST_P(CatalogFull, SqueezeAndLiftIsStableAndReportsDamageByRule) {
  const EpisodeSummary r = catalog_trial::runCatalogTrial(catalog_trial::catalogScenario(GetParam(), 0.0));
  EXPECT_FALSE(r.sim_failure) << r.failure_reason;
  EXPECT_TRUE(r.damage_evaluated);
  EXPECT_GT(r.damage_margin, 0.0);
  std::cout << "[catalog] " << GetParam() << " nodes " << r.object_nodes << " substeps " << r.substeps << " grip "
            << r.grasp_force_N << " N lift " << r.lift_height_m << " m success " << r.success << " damaged "
            << r.damaged << " (" << r.damage_rule << ", margin " << r.damage_margin << ") wall " << r.wall_time_s
            << " s\n";
}

INSTANTIATE_TEST_SUITE_P(AllCategories, CatalogFull, ::testing::ValuesIn(categoryNames()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
