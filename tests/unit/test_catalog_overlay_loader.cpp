// The catalog overlay loader (sim/catalog_overlay_loader.h): what it replaces and what it keeps, that
// malformed overlays are refused with errors naming the overlay file and the field, and that a
// scenario's object.catalog_overlay reaches the object the twin builds. The overlay text is written
// here by hand; tests/calibration/test_catalog_overlay_roundtrip.cpp runs it from a real fit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/error.h"
#include "sim/catalog_overlay_loader.h"
#include "sim/grasp_scene.h"
#include "sim/object_variation.h"
#include "sim/scenario.h"

using namespace twin;
namespace fs = std::filesystem;

namespace {

const ObjectCatalog& baseCatalog() {
  static const ObjectCatalog c = loadObjectCatalog(defaultCatalogPath());
  return c;
}

// The shape `twin calibrate fit` writes, cut to what the loader reads (values unlike the catalog's).
std::string overlay(const std::string& kiwi_E = "2.1e5", const std::string& kiwi_kPa = "35.1",
                    const std::string& extra = "") {
  return "format: twin-catalog-overlay-v1\n"
         "objects:\n"
         "  kiwi:\n"
         "    youngs_modulus_Pa: {value: " + kiwi_E + ", p10: 1.1e5, p90: 6.1e5, trials: 32, basis: twin_contact_law}\n"
         "    youngs_modulus_hertz_Pa: {value: 2.7e5, p10: 1.4e5, p90: 6.9e5}\n"
         "    damping: {hunt_crossley_c_s_per_m: ~, reason: not identifiable}\n"
         "    damage:\n"
         "      rule: bruise_pressure\n"
         "      contact_pressure_kPa: {value: " + kiwi_kPa + ", p10: 20, p90: 60, trials: 32}\n"
         "      hertz_peak_pressure_at_rupture_Pa: {median: 42800, p10: 20000, p90: 80000}\n" + extra;
}

/// The overlay must be refused with an InputError naming ovl.yaml, exactly `field`, and `expected`.
void expectRefused(const std::string& text, const std::string& field, const std::string& expected) {
  ObjectCatalog c = baseCatalog();
  try {
    applyCatalogOverlayText(c, text, "ovl.yaml");
    ADD_FAILURE() << "accepted an overlay that should fail at " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "ovl.yaml") << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  // Nothing is applied when any part is wrong.
  EXPECT_EQ(c.find("kiwi").nominal.youngs_modulus_Pa, baseCatalog().find("kiwi").nominal.youngs_modulus_Pa);
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("twin_overlay_loader_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

}  // namespace

TEST(CatalogOverlay, ReplacesModulusRangeAndThresholdOfListedCategoriesOnly) {
  ObjectCatalog c = baseCatalog();
  ASSERT_NE(baseCatalog().find("kiwi").nominal.youngs_modulus_Pa, 2.1e5);
  const auto changed = applyCatalogOverlayText(c, overlay(), "ovl.yaml");
  ASSERT_EQ(changed, std::vector<std::string>{"kiwi"});
  const CategorySpec& kiwi = c.find("kiwi");
  EXPECT_DOUBLE_EQ(kiwi.nominal.youngs_modulus_Pa, 2.1e5);
  EXPECT_DOUBLE_EQ(kiwi.variation.youngs_modulus_Pa.nominal, 2.1e5);
  EXPECT_DOUBLE_EQ(kiwi.variation.youngs_modulus_Pa.range.min, 1.1e5);
  EXPECT_DOUBLE_EQ(kiwi.variation.youngs_modulus_Pa.range.max, 6.1e5);
  ASSERT_TRUE(kiwi.damage_thresholds[DamageCriterion::contact_pressure_kPa].has_value());
  EXPECT_DOUBLE_EQ(*kiwi.damage_thresholds[DamageCriterion::contact_pressure_kPa], 35.1);
  EXPECT_NE(kiwi.sources.find("ovl.yaml"), std::string::npos) << kiwi.sources;
  // What the overlay does not fit stays: Poisson ratio, density, the per-trial threshold spread.
  const CategorySpec& before = baseCatalog().find("kiwi");
  EXPECT_EQ(kiwi.nominal.poisson_ratio, before.nominal.poisson_ratio);
  EXPECT_EQ(kiwi.nominal.density_kg_m3, before.nominal.density_kg_m3);
  EXPECT_EQ(kiwi.threshold_scale.min, before.threshold_scale.min);
  EXPECT_EQ(c.find("mango").nominal.youngs_modulus_Pa, baseCatalog().find("mango").nominal.youngs_modulus_Pa);
  // The twin's object is drawn from the new values.
  EXPECT_DOUBLE_EQ(nominalObjectInstance(kiwi).material.youngs_modulus_Pa, 2.1e5);
}

// `fit` lists a category whose trials could not be mapped under not_mapped (reference only) and
// leaves it out of objects; the categories it did map still load.
TEST(CatalogOverlay, NotMappedCategoriesAreSkippedAndNamedWhenNothingElseIsThere) {
  ObjectCatalog c = baseCatalog();
  const std::string listed = "not_mapped:\n  tomato: none of its 1 trials could be mapped to the twin\n";
  EXPECT_EQ(applyCatalogOverlayText(c, overlay() + listed, "ovl.yaml"), std::vector<std::string>{"kiwi"});
  EXPECT_DOUBLE_EQ(c.find("kiwi").nominal.youngs_modulus_Pa, 2.1e5);
  EXPECT_EQ(c.find("tomato").nominal.youngs_modulus_Pa, baseCatalog().find("tomato").nominal.youngs_modulus_Pa);
  expectRefused("format: twin-catalog-overlay-v1\nobjects: {}\n" + listed, "objects",
                "at least one category; tomato was not mapped: none of its 1 trials could be mapped to the twin");
}

TEST(CatalogOverlay, WithoutPercentilesTheCatalogSpreadFollowsTheNominal) {
  ObjectCatalog c = baseCatalog();
  applyCatalogOverlayText(c,
                          "format: twin-catalog-overlay-v1\nobjects:\n  kiwi:\n"
                          "    youngs_modulus_Pa: {value: 1.35e5, basis: twin_contact_law}\n",
                          "ovl.yaml");
  const VariedValue& before = baseCatalog().find("kiwi").variation.youngs_modulus_Pa;
  const VariedValue& after = c.find("kiwi").variation.youngs_modulus_Pa;
  const double s = 1.35e5 / before.nominal;
  EXPECT_NEAR(after.range.min, before.range.min * s, 1e-9 * after.range.min);
  EXPECT_NEAR(after.range.max, before.range.max * s, 1e-9 * after.range.max);
  // No damage section: the catalog's threshold stays.
  EXPECT_EQ(c.find("kiwi").damage_thresholds[DamageCriterion::contact_pressure_kPa],
            baseCatalog().find("kiwi").damage_thresholds[DamageCriterion::contact_pressure_kPa]);
}

TEST(CatalogOverlay, MalformedOverlaysNameFileAndField) {
  std::string wrong_tag = overlay();
  wrong_tag.replace(wrong_tag.find("v1"), 2, "v0");
  expectRefused(wrong_tag, "format", "expected 'twin-catalog-overlay-v1'");
  expectRefused(overlay() + "  durian:\n    youngs_modulus_Pa: {value: 1e5, basis: twin_contact_law}\n", "objects.durian",
                "no category named 'durian'");
  expectRefused(overlay("-2.1e5"), "objects.kiwi.youngs_modulus_Pa.value", "expected a positive number, found -210000");
  expectRefused(overlay("0"), "objects.kiwi.youngs_modulus_Pa.value", "expected a positive number");
  expectRefused(overlay("stiff"), "objects.kiwi.youngs_modulus_Pa.value", "expected a finite number, found 'stiff'");
  expectRefused(overlay("[1, 2]"), "objects.kiwi.youngs_modulus_Pa.value", "expected a finite number, found a list");
  expectRefused(overlay("2.1e5", "soft"), "objects.kiwi.damage.contact_pressure_kPa.value",
                "expected a finite number, found 'soft'");
  expectRefused(overlay("2.1e5", "-1"), "objects.kiwi.damage.contact_pressure_kPa.value", "expected a positive number");
  expectRefused(overlay("7e5"), "objects.kiwi.youngs_modulus_Pa.value", "expected p10 <= value <= p90");
  // A criterion the category's rule (bruise_pressure) does not have, and a misspelt key.
  expectRefused(overlay("2.1e5", "35.1", "      volume_loss: {value: 0.1}\n"), "objects.kiwi.damage.volume_loss",
                "is not a criterion of the category's rule 'bruise_pressure'");
  expectRefused(overlay() + "    youngs_modulus: 3\n", "objects.kiwi.youngs_modulus", "unknown key");
  // An overlay written before the twin mapping (Hertz E, no basis) is refused, not applied.
  expectRefused("format: twin-catalog-overlay-v1\nobjects:\n  kiwi:\n    youngs_modulus_Pa: {value: 2.7e5, p10: 1.4e5, p90: 6.9e5}\n",
                "objects.kiwi.youngs_modulus_Pa.basis", "re-run `twin calibrate fit`");
  // A value the writer could not compute is null with its reason, which the error repeats.
  expectRefused("format: twin-catalog-overlay-v1\nobjects:\n  kiwi:\n    youngs_modulus_Pa: {value: ~, reason: no twin mapping}\n",
                "objects.kiwi.youngs_modulus_Pa.value", "found null (no twin mapping)");
  expectRefused("format: twin-catalog-overlay-v1\nobjects: {}\n", "objects", "at least one category");
  expectRefused("- a list\n", "", "expected a map");

  ObjectCatalog c = baseCatalog();
  try {
    applyCatalogOverlay(c, "/nonexistent/overlay.yaml");
    ADD_FAILURE() << "opened a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/overlay.yaml");
  }
}

TEST(CatalogOverlay, ScenarioKeyResolvesRelativeToTheScenarioAndReachesTheObject) {
  const TempDir dir;
  dir.write("overlay.yaml", overlay());
  fs::create_directories(dir.path / "scenarios");
  const std::string scn = dir.write("scenarios/kiwi.yaml", "object: {category: kiwi, catalog_overlay: ../overlay.yaml}\n");
  const Scenario s = loadScenario(scn);
  EXPECT_TRUE(fs::path(s.object.catalog_overlay).is_absolute()) << s.object.catalog_overlay;
  EXPECT_TRUE(fs::equivalent(s.object.catalog_overlay, dir.path / "overlay.yaml"));
  const ResolvedObject r = resolveObject(s);
  EXPECT_DOUBLE_EQ(r.material.youngs_modulus_Pa, 2.1e5);
  ASSERT_TRUE(r.damage_thresholds[DamageCriterion::contact_pressure_kPa].has_value());
  EXPECT_DOUBLE_EQ(*r.damage_thresholds[DamageCriterion::contact_pressure_kPa], 35.1);
  // Without the key the same category resolves to the catalog's values.
  const Scenario plain = loadScenario(dir.write("scenarios/plain.yaml", "object: {category: kiwi}\n"));
  EXPECT_DOUBLE_EQ(resolveObject(plain).material.youngs_modulus_Pa, baseCatalog().find("kiwi").nominal.youngs_modulus_Pa);

  // Errors: no category, a missing file, a malformed overlay (reported at load, naming the overlay).
  try {
    loadScenario(dir.write("scenarios/bad1.yaml", "object: {catalog_overlay: ../overlay.yaml}\n"));
    ADD_FAILURE() << "accepted an overlay without a category";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "object.catalog_overlay") << e.what();
  }
  try {
    loadScenario(dir.write("scenarios/bad2.yaml", "object: {category: kiwi, catalog_overlay: nowhere.yaml}\n"));
    ADD_FAILURE() << "accepted a missing overlay";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "object.catalog_overlay") << e.what();
    EXPECT_NE(std::string(e.what()).find("nowhere.yaml"), std::string::npos) << e.what();
  }
  const std::string broken = dir.write("broken.yaml", overlay("-1"));
  try {
    loadScenario(dir.write("scenarios/bad3.yaml", "object: {category: kiwi, catalog_overlay: " + broken + "}\n"));
    ADD_FAILURE() << "accepted a malformed overlay";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), broken) << e.what();
    EXPECT_EQ(e.field(), "objects.kiwi.youngs_modulus_Pa.value") << e.what();
  }
}
