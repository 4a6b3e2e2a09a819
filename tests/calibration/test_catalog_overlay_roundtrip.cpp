// Issue #6 point 4, end to end on the real kiwi trials (skipped when ../shared/data is absent): fit ->
// twin mapping (one Bullet reference squeeze) -> overlay file -> loaded into the object catalog and
// through a scenario's object.catalog_overlay into the object the twin builds. Only kiwi is fitted,
// to keep this to one reference squeeze.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>

#include "calibration/calibration_pipeline.h"
#include "calibration/catalog_overlay.h"
#include "calibration/fruit_trial_reader.h"
#include "calibration/trial_log_format.h"
#include "calibration/twin/twin_catalog_mapping.h"
#include "cli_fixture.h"
#include "sim/catalog_overlay_loader.h"
#include "sim/grasp_scene.h"
#include "sim/scenario.h"

namespace cal = twin::calibration;
using cli_fixture::RealData;

TEST_F(RealData, KiwiOverlayFromTheFitIsWhatTheCatalogAndTheScenarioObjectUse) {
  std::vector<cal::SqueezeTrial> kiwi;
  for (cal::SqueezeTrial& t : cal::loadFruitSqueezeDataset(fruit_dir_))
    if (t.category == "kiwi") kiwi.push_back(std::move(t));
  ASSERT_EQ(kiwi.size(), 32u);
  const cal::CalibrationModel model = cal::fitCalibrationModel(kiwi, {}, cal::CalibrateOptions{});
  const auto twin_values = cal::mapModelToTwin(model, kiwi, nullptr);
  ASSERT_EQ(twin_values.count("kiwi"), 1u);
  const cal::TwinCatalogValues& v = twin_values.at("kiwi");
  std::printf("kiwi twin mapping: E_twin %.4g Pa (p10 %.4g, p90 %.4g; %.4f x Hertz), bruise %.2f kPa vs Hertz p0 %.2f kPa; "
              "reference %.3g Pa to %.2f mm, %d nodes, %.1f s\n",
              v.youngs_modulus_Pa.median, v.youngs_modulus_Pa.p10, v.youngs_modulus_Pa.p90, v.twin_over_hertz_E.median,
              v.bruise_pressure_kPa.median, model.categories.at("kiwi").peak_pressure_at_rupture_Pa.median * 1e-3,
              v.reference_E_Pa, v.reference_closure_mm, v.reference_nodes, v.reference_wall_s);
  EXPECT_EQ(v.youngs_modulus_Pa.n, 32);
  EXPECT_EQ(v.reference_nodes, 405);
  // The twin's sphere is stiffer than Hertz's (docs/calibration.md: 1.19-1.27x), so the E it needs
  // is lower than the Hertz E, and its node pressure at the same force lower than Hertz's p0.
  EXPECT_GT(v.twin_over_hertz_E.median, 0.6);
  EXPECT_LT(v.twin_over_hertz_E.median, 0.95);
  EXPECT_LT(v.bruise_pressure_kPa.median, model.categories.at("kiwi").peak_pressure_at_rupture_Pa.median * 1e-3);

  const std::string overlay = (tmp_ / "overlay.yaml").string();
  cal::writeCatalogOverlay(overlay, model, twin_values);
  const YAML::Node file = YAML::LoadFile(overlay)["objects"]["kiwi"];
  const double E_file = file["youngs_modulus_Pa"]["value"].as<double>();
  const double kPa_file = file["damage"]["contact_pressure_kPa"]["value"].as<double>();
  EXPECT_NEAR(E_file, v.youngs_modulus_Pa.median, 1e-5 * E_file);  // 6 significant digits in the file
  EXPECT_NEAR(kPa_file, v.bruise_pressure_kPa.median, 1e-5 * kPa_file);

  twin::ObjectCatalog catalog = twin::loadObjectCatalog(twin::defaultCatalogPath());
  const double catalog_E = catalog.find("kiwi").nominal.youngs_modulus_Pa;
  EXPECT_EQ(twin::applyCatalogOverlay(catalog, overlay), std::vector<std::string>{"kiwi"});
  const twin::CategorySpec& spec = catalog.find("kiwi");
  EXPECT_NE(spec.nominal.youngs_modulus_Pa, catalog_E);
  EXPECT_DOUBLE_EQ(spec.nominal.youngs_modulus_Pa, E_file);
  EXPECT_DOUBLE_EQ(spec.variation.youngs_modulus_Pa.range.min, file["youngs_modulus_Pa"]["p10"].as<double>());
  EXPECT_DOUBLE_EQ(spec.variation.youngs_modulus_Pa.range.max, file["youngs_modulus_Pa"]["p90"].as<double>());
  EXPECT_DOUBLE_EQ(*spec.damage_thresholds[twin::DamageCriterion::contact_pressure_kPa], kPa_file);

  const std::string scenario = (tmp_ / "kiwi_scenario.yaml").string();
  std::ofstream(scenario) << "object: {category: kiwi, catalog_overlay: overlay.yaml}\n";
  const twin::ResolvedObject object = twin::resolveObject(twin::loadScenario(scenario));
  EXPECT_DOUBLE_EQ(object.material.youngs_modulus_Pa, E_file);
  EXPECT_DOUBLE_EQ(*object.damage_thresholds[twin::DamageCriterion::contact_pressure_kPa], kPa_file);
}

// A trial whose curve fits an object the twin cannot hold (a force step from 0 to 9999 N fits
// E_twin = 39 Pa, measured 2026-12-14, below the 100 Pa an overlay may set) is counted, not mapped;
// so is a trial of one row, whose fits fail. Before, such values went into the overlay and the twin
// refused the whole file. No real data needed: one reference squeeze, for the stepped trial.
TEST(TwinMapping, TrialsTheTwinCouldNotLoadAreCountedNotMapped) {
  std::string step = "# format: rig-export-v1\n# category: tomato\n# outcome: ruptured\n# rupture_force_N: 4.2\n"
                     "t_s,gripper_aperture_mm,gelsight_force_N\n";
  for (int i = 0; i < 200; ++i)
    step += std::to_string(0.02 * i) + "," + std::to_string(60 - 0.1 * i) + "," + (i < 100 ? "0" : "9999") + "\n";
  const std::string one_row = "# format: rig-export-v1\n# category: peach\n# outcome: ruptured\n# rupture_force_N: 4.2\n"
                              "t_s,gripper_aperture_mm,gelsight_force_N\n0,60,0\n";
  const std::vector<cal::SqueezeTrial> trials = {cal::parseRigExportLog(step, "step.csv"),
                                                 cal::parseRigExportLog(one_row, "one_row.csv")};
  const cal::CalibrationModel model = cal::fitCalibrationModel(trials, {}, cal::CalibrateOptions{});
  const auto mapped = cal::mapModelToTwin(model, trials, nullptr);
  const cal::TwinCatalogValues& tomato = mapped.at("tomato");
  EXPECT_EQ(tomato.youngs_modulus_Pa.n, 0);
  EXPECT_EQ(tomato.trials_implausible, 1);
  EXPECT_EQ(tomato.trials_failed, 0);
  const cal::TwinCatalogValues& peach = mapped.at("peach");
  EXPECT_EQ(peach.youngs_modulus_Pa.n, 0);
  EXPECT_EQ(peach.trials_failed, 1);
  // Neither reaches the overlay's objects; both are listed with their reasons.
  const YAML::Node overlay = YAML::Load(cal::formatCatalogOverlay(model, mapped));
  EXPECT_EQ(overlay["objects"].size(), 0u);
  EXPECT_NE(overlay["not_mapped"]["tomato"].as<std::string>().find("values outside what the twin accepts: 1"),
            std::string::npos);
  EXPECT_NE(overlay["not_mapped"]["peach"].as<std::string>().find("fits failed: 1"), std::string::npos);
}
