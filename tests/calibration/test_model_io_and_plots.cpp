// Model file round trip and its errors; catalog overlay content; the PNG plotting helper.
#include <gtest/gtest.h>
#include <png.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "calibration/bitmap_font.h"
#include "calibration/calibration_model_io.h"
#include "calibration/calibration_pipeline.h"
#include "calibration/catalog_overlay.h"
#include "calibration/png_plot.h"
#include "core/error.h"
#include "synthetic_fixture.h"

namespace cal = twin::calibration;
namespace fs = std::filesystem;

TEST(ModelIo, RoundTripKeepsPredictions) {
  const synthetic::Population pop = synthetic::makePopulation(12, 11, "io");
  cal::CalibrateOptions o;
  const cal::CalibrationModel model = cal::fitCalibrationModel(pop.trials, {}, o);
  const fs::path p = fs::temp_directory_path() / ("twin_cal_model_" + std::to_string(::getpid()) + ".yaml");
  cal::writeCalibrationModel(p.string(), model);
  const cal::CalibrationModel back = cal::readCalibrationModel(p.string());
  fs::remove(p);
  ASSERT_EQ(back.categories.size(), 1u);
  const auto& a = model.categories.at("synthetic");
  const auto& b = back.categories.at("synthetic");
  ASSERT_EQ(a.rupture_nodes.size(), b.rupture_nodes.size());
  EXPECT_EQ(a.fingertip.a_N_per_mm2, b.fingertip.a_N_per_mm2);
  for (double F : {2.2, 3.0}) {
    const auto pa = cal::predictRupture(model, "synthetic", pop.trials[0], F);
    const auto pb = cal::predictRupture(back, "synthetic", pop.trials[0], F);
    EXPECT_NEAR(pa.prediction.value_N, pb.prediction.value_N, 1e-6);
    EXPECT_NEAR(pa.prediction.high_N, pb.prediction.high_N, 1e-6);
  }
}

TEST(ModelIo, ErrorsNameFileFieldAndLine) {
  const std::string bad =
      "format: twin-calibration-model-v1\ncategories:\n  - name: kiwi\n    fingertip: {a_N_per_mm2: 1, b_N_per_mm: 1}\n"
      "    geometry: {object_radius_mm: 25, poisson_ratio: 0.3}\n    rupture_nodes:\n"
      "      - {until_force_N: 1, feature: quadratic, c0: 1, c1: 1, cov00: 0, cov01: 0, cov11: 0, residual_sd: 1, n_train: 5}\n";
  try {
    cal::parseCalibrationModel(bad, "m.yaml");
    FAIL() << "expected InputError";
  } catch (const twin::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("m.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("categories[0].rupture_nodes[0].feature"), std::string::npos) << m;
    EXPECT_NE(m.find("line 7"), std::string::npos) << m;
  }
  EXPECT_THROW(cal::parseCalibrationModel("format: something-else\ncategories: []\n", "m.yaml"), twin::InputError);
}

TEST(CatalogOverlay, CarriesValuesAndSources) {
  const synthetic::Population pop = synthetic::makePopulation(10, 13, "overlay");
  const cal::CalibrationModel model = cal::fitCalibrationModel(pop.trials, {}, cal::CalibrateOptions{});
  // Twin-mapped values as calibration/twin/twin_catalog_mapping.h would give them (made up here: the
  // writer must put them, not the Hertz ones, where the twin loads from).
  cal::TwinCatalogValues tv;
  tv.youngs_modulus_Pa = cal::summarize({1.1e5, 1.2e5, 1.3e5});
  tv.bruise_pressure_kPa = cal::summarize({30, 31, 32});
  tv.reference_E_Pa = 3.5e5;
  tv.setup = "test set-up";
  const YAML::Node n = YAML::Load(cal::formatCatalogOverlay(model, {{"synthetic", tv}}));
  EXPECT_EQ(n["format"].as<std::string>(), "twin-catalog-overlay-v1");
  const YAML::Node o = n["objects"]["synthetic"];
  EXPECT_DOUBLE_EQ(o["youngs_modulus_Pa"]["value"].as<double>(), 1.2e5);
  EXPECT_EQ(o["youngs_modulus_Pa"]["basis"].as<std::string>(), "twin_contact_law");
  EXPECT_EQ(o["youngs_modulus_Pa"]["twin_reference"]["setup"].as<std::string>(), "test set-up");
  EXPECT_DOUBLE_EQ(o["damage"]["contact_pressure_kPa"]["value"].as<double>(), 31.0);
  EXPECT_NEAR(o["youngs_modulus_hertz_Pa"]["value"].as<double>(), model.categories.at("synthetic").youngs_modulus_Pa.median,
              1e-6 * model.categories.at("synthetic").youngs_modulus_Pa.median);
  EXPECT_GT(o["youngs_modulus_hertz_Pa"]["value"].as<double>(), 1e5);
  EXPECT_GT(o["damage"]["hertz_peak_pressure_at_rupture_Pa"]["median"].as<double>(), 0.0);
  EXPECT_FALSE(o["youngs_modulus_Pa"]["source"].as<std::string>().empty());
  EXPECT_TRUE(o["damping"]["reason"].IsDefined());
  EXPECT_GT(o["damage"]["logistic_force_N"]["f50"].as<double>(), 2.0);
  // Without a twin mapping the twin's fields are null with the reason, never the Hertz values.
  const YAML::Node bare = YAML::Load(cal::formatCatalogOverlay(model, {}))["objects"]["synthetic"];
  EXPECT_TRUE(bare["youngs_modulus_Pa"]["value"].IsNull());
  EXPECT_TRUE(bare["youngs_modulus_Pa"]["reason"].IsDefined());
  EXPECT_TRUE(bare["damage"]["contact_pressure_kPa"]["value"].IsNull());
}

// One unusable trial of a new category (a single row) made `fit` write that category with null
// twin values, and the twin then refused the whole overlay, the good categories with it. A category
// whose mapping was computed but mapped nothing is now left out and listed with the reason.
TEST(CatalogOverlay, ACategoryThatMappedNoTrialIsLeftOutWithItsReason) {
  const synthetic::Population pop = synthetic::makePopulation(10, 13, "overlay");
  const cal::CalibrationModel model = cal::fitCalibrationModel(pop.trials, {}, cal::CalibrateOptions{});
  cal::TwinCatalogValues none;  // the mapping ran, no trial mapped
  none.trials_failed = 3;
  none.trials_beyond_cap = 7;
  none.trials_implausible = 2;
  const YAML::Node n = YAML::Load(cal::formatCatalogOverlay(model, {{"synthetic", none}}));
  EXPECT_FALSE(n["objects"]["synthetic"].IsDefined());
  const int trials = model.categories.at("synthetic").trials;
  ASSERT_GT(trials, 0);
  EXPECT_EQ(n["not_mapped"]["synthetic"].as<std::string>(),
            "none of its " + std::to_string(trials) +
                " trials could be mapped to the twin (fits failed: 3, beyond the set-up's closure cap: 7, values outside "
                "what the twin accepts: 2); the twin keeps the catalog's values");
  // A mapped category has no not_mapped entry.
  cal::TwinCatalogValues tv;
  tv.youngs_modulus_Pa = cal::summarize({1.2e5});
  tv.bruise_pressure_kPa = cal::summarize({31});
  EXPECT_FALSE(YAML::Load(cal::formatCatalogOverlay(model, {{"synthetic", tv}}))["not_mapped"].IsDefined());
}

TEST(PngPlot, NiceTicksAndGlyphs) {
  const auto t = cal::niceTicks(0.0, 9.7, 5);
  ASSERT_GE(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t[0], 0.0);
  EXPECT_DOUBLE_EQ(t[1], 2.0);
  EXPECT_NE(cal::glyphColumns('8')[0], 0);
  EXPECT_EQ(cal::glyphColumns(' ')[2], 0);
}

TEST(PngPlot, WritesAReadablePngOfTheRightSize) {
  cal::PlotFigure fig(320, 200, "test 1.5", "x mm", "y N");
  fig.addLine({0, 1, 2}, {0, 1, 4}, cal::seriesColor(0), 2, "line");
  fig.addPoints({0.5, 1.5}, {1, 2}, cal::seriesColor(1), 2, "points");
  fig.addIntervals({1.0}, {0.5}, {1.5}, cal::seriesColor(2));
  const auto rgb = fig.renderRgb();
  ASSERT_EQ(rgb.size(), 320u * 200u * 3u);
  std::size_t dark = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3)
    if (rgb[i] < 100 && rgb[i + 1] < 100 && rgb[i + 2] < 100) ++dark;
  EXPECT_GT(dark, 500u);  // frame, ticks and text were drawn
  const fs::path p = fs::temp_directory_path() / ("twin_cal_plot_" + std::to_string(::getpid()) + ".png");
  fig.savePng(p.string());
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&image, p.string().c_str()));
  EXPECT_EQ(image.width, 320u);
  EXPECT_EQ(image.height, 200u);
  png_image_free(&image);
  fs::remove(p);
}
