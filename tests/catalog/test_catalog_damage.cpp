// Every material class whose hazard is squeezing, in simulation: one category per class squeezed (no lift) by
// the gripper gently (0.3 N, closing at 20 mm/s, the 2F-85's slowest) and excessively (60 N, half the
// servo cap and far above the 1.5-13 N at which the real kiwis, bananas and mangoes ruptured, at
// 50 mm/s). The gentle squeeze must leave it undamaged and the excessive one must damage it, by the
// class's declared rule. Label `catalog`.
//
// Speed matters, as it does for real fruit: the button mushroom closed on at 50 mm/s and 0.3 N reads
// a 41.6 kPa peak (threshold 30 kPa) from the pads' impact; at 20 mm/s 28.3 kPa (measured).
//
// Silicone is left out: its declared rule is tearing at the elongation at break, which a squeeze
// between flat pads does not produce. Measured: the squeeze ball pressed flat at 60 N reached 0.33
// of its elongation limit and is undamaged, as a real one would be. Squeezing is not its hazard.
#include <gtest/gtest.h>

#include "../scenario/catalog_trial.h"

using namespace twin;

class CatalogDamage : public ::testing::TestWithParam<const char*> {};

TEST_P(CatalogDamage, GentleSqueezeIsHarmlessAndExcessiveSqueezeDamages) {
  const auto run = [&](double force_N, double close_speed_m_s) {
    const EpisodeSummary r =
        catalog_trial::runCatalogTrial(catalog_trial::catalogScenario(GetParam(), force_N, 0.0, close_speed_m_s));
    EXPECT_FALSE(r.sim_failure) << r.failure_reason;
    EXPECT_TRUE(r.damage_evaluated);
    std::cout << "[damage] " << GetParam() << " at " << force_N << " N, " << close_speed_m_s * 1e3
              << " mm/s: damaged " << r.damaged << " ("
              << r.damage_rule << ", margin " << r.damage_margin << "), peak " << r.peak_contact_pressure_kPa
              << " kPa, compressive strain " << r.max_compressive_strain << "\n";
    return r;
  };
  EXPECT_FALSE(run(0.3, 0.02).damaged);
  EXPECT_TRUE(run(60.0, 0.05).damaged);
}

INSTANTIATE_TEST_SUITE_P(OnePerClass, CatalogDamage,
                         ::testing::Values("tomato", "button_mushroom", "foam_ball",
                                           "kitchen_sponge", "pet_disposable_cup", "eps_foam_cup", "chips_bag",
                                           "bread_roll"));
