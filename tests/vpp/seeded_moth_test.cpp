// Equilibrium-seeded dynamic runs of the Moth (issue 6): scenarios/moth_reach_seeded.yaml
// starts from the static VPP's solution with all six DOFs free and the boat's
// controllers active (trim_to_balance on the crew, the flat and the rudder; the wand on
// the main flap), and must stay at that state in a constant wind.
#include <cmath>

#include <gtest/gtest.h>

#include "host/plugin_host.hpp"
#include "host/scenario.hpp"
#include "host/simulation.hpp"
#include "pasim/units.hpp"
#include "pasim/vpp/seed.hpp"
#include "temp_files.hpp"

using namespace pasim;

namespace {
const std::filesystem::path source_dir = PASIM_SOURCE_DIR;
}

TEST(EquilibriumSeed, TheMothStaysAtItsFoilingEquilibriumForAMinute) {
  auto scenario = host::load_scenario(source_dir / "scenarios/moth_reach_seeded.yaml");
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  const vpp::EquilibriumResult e = vpp::seed_from_equilibrium(*scenario, plugins);
  ASSERT_TRUE(e.converged && e.within_ranges) << e.solver.message;
  // The seed: foiling, the crew hiked out to the end of the wing, the sail depowered.
  EXPECT_LT(e.state.position_ned.z(), -0.5);
  EXPECT_TRUE(e.depowered);
  EXPECT_DOUBLE_EQ(e.solution.roll_trim, 1.45);
  EXPECT_NEAR(e.state.attitude[0], 20.0 * units::deg, 1e-12);
  test::TempDir dir;
  host::Simulation sim(*scenario, plugins);
  host::RunOptions options;
  options.output_directory = dir.path();
  const host::RunResult r = sim.run(options);
  ASSERT_TRUE(r.summary.completed) << r.summary.stop_reason;
  EXPECT_DOUBLE_EQ(r.summary.end_time, 60.0);
  // Drift over 60 s (stated tolerances): 0.01 deg in heel, pitch and heading, 1 mm in
  // ride height, 1 mm/s in speed.
  const RigidBodyState& s = r.final_state;
  EXPECT_NEAR(s.attitude[0], e.state.attitude[0], 0.01 * units::deg);
  EXPECT_NEAR(s.attitude[1], e.state.attitude[1], 0.01 * units::deg);
  EXPECT_NEAR(s.attitude[2], 0.0, 0.01 * units::deg);
  EXPECT_NEAR(s.position_ned.z(), e.state.position_ned.z(), 1e-3);
  EXPECT_NEAR(s.velocity_body.norm(), e.state.velocity_body.norm(), 1e-3);
  const auto& a = sim.adjustments();
  const auto& boat = *scenario->boat;
  EXPECT_NEAR(a[boat.adjustment_index("crew_y")], e.solution.roll_trim, 1e-3);
  EXPECT_NEAR(a[boat.adjustment_index("flat")], e.solution.depower_trim, 1e-3);
  EXPECT_NEAR(a[boat.adjustment_index("rudder")], e.solution.rudder, 0.01 * units::deg);
}

TEST(EquilibriumSeed, RollByNeedsRollFreeAndRealAdjustments) {
  test::TempDir dir;
  const std::string boat = "boat: " + (source_dir / "boats/moth/moth.yaml").string() + "\n";
  const auto unknown = dir.write("unknown.yaml", boat +
                                                     "initial:\n  equilibrium: {tws: 10 kn, twa: 90 deg, rudder: rudder,"
                                                     " roll_by: [crew_z]}\ntime: {duration: 1 s, step: 0.01 s}\n");
  const ConfigError e1 = test::config_error([&] { host::load_scenario(unknown); });
  EXPECT_EQ(e1.where().line, 3);
  EXPECT_NE(std::string(e1.what()).find("no adjustment 'crew_z'"), std::string::npos) << e1.what();
  const auto held = dir.write("held.yaml", boat +
                                               "initial:\n  equilibrium: {tws: 10 kn, twa: 90 deg, rudder: rudder,"
                                               " roll_by: [crew_y]}\ndofs: [surge, sway, heave, pitch, yaw]\n"
                                               "time: {duration: 1 s, step: 0.01 s}\n");
  auto scenario = host::load_scenario(held);
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  const ConfigError e2 = test::config_error([&] { vpp::seed_from_equilibrium(*scenario, plugins); });
  EXPECT_NE(std::string(e2.what()).find("roll is not free"), std::string::npos) << e2.what();
}
