// End to end in one process: the test boat's scenario through the real plugins.
#include <fstream>

#include <gtest/gtest.h>

#include "host/scenario.hpp"
#include "host/simulation.hpp"
#include "records.hpp"
#include "temp_files.hpp"

using namespace pasim;
using namespace pasim::host;

namespace {
const std::filesystem::path source_dir = PASIM_SOURCE_DIR;

RunResult run_in(const ScenarioSpec& scenario, const std::filesystem::path& output_directory) {
  PluginHost host({PASIM_BUILD_PLUGIN_DIR});
  Simulation sim(scenario, host);
  RunOptions options;
  options.output_directory = output_directory;
  return sim.run(options);
}

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}
}  // namespace

TEST(Simulation, TestBoxSettlesAtItsArchimedesDraftAndTerminalSpeed) {
  test::TempDir dir;
  const RunResult r = run_in(*load_scenario(source_dir / "scenarios/test_box.yaml"), dir.path());
  EXPECT_TRUE(r.summary.completed);
  EXPECT_EQ(r.summary.stop_reason, "end time");
  EXPECT_EQ(r.summary.steps, 6000);
  // Draft T = m / (rho L B) = 200 / (1025.9 * 2 * 1) (boats/test_box/README.md).
  EXPECT_NEAR(r.final_state.position_ned.z(), 200.0 / (1025.9 * 2.0), 1e-5);
  EXPECT_NEAR(r.final_state.attitude[0], 0.0, 1e-4);
  // Terminal speed 0.6 * 100 N / 20 N s/m = 3 m/s, time constant 10 s: 60 s is 6 tau.
  EXPECT_NEAR(r.final_state.velocity_body.x(), 3.0 * (1.0 - std::exp(-6.0)), 2e-3);
  const auto lines = lines_of(dir.path() / "test_box.csv");
  ASSERT_EQ(lines.size(), 602u);  // header + 601 samples at 0.1 s
  EXPECT_EQ(lines[0].rfind("time_s,north_m,east_m,down_m,heel_deg,", 0), 0u);
  EXPECT_NE(lines[0].find("controls/throttle,demand/throttle,limited/throttle,force/gravity/fx_N"), std::string::npos);
}

TEST(Simulation, CapsizeStopsWithAnEventAndKeepsTheRecord) {
  test::TempDir dir;
  dir.write("boats/top_heavy.yaml",
            "name: top_heavy\n"
            "mass: {parts: [{name: box, mass: 200 kg, cg: [0, 0, -1.5 m], gyradius: [0.35 m, 0.6 m, 0.65 m]}]}\n"
            "elements:\n"
            "  gravity: {model: gravity}\n"
            "  hull: {model: box_hull, parameters: {length: 2 m, beam: 1 m, depth: 0.5 m}}\n"
            "integrator: {name: rk4}\n");
  const auto file = dir.write("s.yaml",
                              "boat: boats/top_heavy.yaml\n"
                              "initial: {position: [0, 0, 0.0975 m], attitude: [2 deg, 0, 0]}\n"
                              "dofs: [heave, roll]\n"
                              "time: {duration: 60 s, step: 0.01 s}\n"
                              "stop: {max_heel: 45 deg}\n"
                              "outputs: [{sink: csv, every: 1 s, parameters: {file: capsize.csv}}]\n");
  const RunResult r = run_in(*load_scenario(file), dir.path());
  EXPECT_FALSE(r.summary.completed);
  EXPECT_NE(r.summary.stop_reason.find("capsize"), std::string::npos) << r.summary.stop_reason;
  EXPECT_LT(r.summary.end_time, 60.0);
  const auto lines = lines_of(dir.path() / "capsize.csv");
  // Every whole second up to the stop, plus the capsized sample itself.
  EXPECT_EQ(static_cast<long long>(lines.size()), 1 + r.samples_recorded);
  EXPECT_EQ(static_cast<long long>(lines.size()), 1 + 1 + static_cast<long long>(r.summary.end_time) + 1);
  const std::string last = lines.back();
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), r.summary.end_time, 1e-9);
}

TEST(Simulation, LockedDofsStayPut) {
  const auto scenario = load_scenario(source_dir / "scenarios/test_box.yaml");
  scenario->free_dofs = {true, false, true, false, false, false};  // surge and heave only
  scenario->outputs.clear();
  const RunResult r = run_in(*scenario, ".");
  EXPECT_DOUBLE_EQ(r.final_state.attitude[0], 5.0 * units::deg);  // heel held at its initial value
  EXPECT_DOUBLE_EQ(r.final_state.velocity_body.y(), 0.0);
  EXPECT_DOUBLE_EQ(r.final_state.rates_body.x(), 0.0);
}


TEST(Simulation, BoatFilePluginPathsAreSearched) {
  test::TempDir dir;
  const std::string boat = "name: with_own_plugin\n"
                           "plugin_paths: [" PASIM_TEST_PLUGIN_DIR "]\n"
                           "mass: {parts: [{name: box, mass: 10 kg, cg: [0, 0, 0]}]}\n"
                           "elements:\n"
                           "  lift: {model: good_force, parameters: {lift: 98.0665 N}}\n"
                           "  gravity: {model: gravity}\n"
                           "integrator: {name: rk4}\n";
  dir.write("boat.yaml", boat);
  const auto file = dir.write("s.yaml", "boat: boat.yaml\ntime: {duration: 1 s, step: 0.1 s}\n");
  // The host knows only the build's plugins; good_force comes from the boat's plugin_paths.
  const RunResult r = run_in(*load_scenario(file), dir.path());
  EXPECT_TRUE(r.summary.completed);
  EXPECT_NEAR(r.final_state.velocity_body.z(), 0.0, 1e-9);  // lift balances the weight
}

TEST(Simulation, OperatorCommandsReachTheWindAtTheirTime) {
  // The Moth foiling at 12 kn (scenarios/moth_reach_seeded.yaml, 1 s): at 0.5 s the
  // operator holds the wind at 16 kn. The sail's drive (its force along the hull)
  // changes at that step and not before; a command no model knows is an event too.
  auto scenario = load_scenario(source_dir / "scenarios/moth_reach_seeded.yaml");
  scenario->duration = 1.0;
  scenario->equilibrium.reset();  // start from the seed's neighbourhood: no VPP here
  scenario->initial.position_ned = Vec3(0.0, 0.0, -0.87);
  scenario->initial.attitude = Vec3(20.0 * units::deg, -0.94 * units::deg, 0.0);
  scenario->initial.velocity_body = Vec3(9.0, 0.0, 0.0);
  scenario->outputs[0].every = scenario->step;
  PluginHost host({PASIM_BUILD_PLUGIN_DIR});
  Simulation sim(*scenario, host);
  sim.queue_command({0.5, "tws", {16.0 * units::knot}});
  sim.queue_command({0.8, "reef_everything", {}});
  test::TempDir dir;
  RunOptions options;
  options.output_directory = dir.path();
  const RunResult r = sim.run(options);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0], "t = 0.5 s: command 'tws' taken by constant_wind");
  EXPECT_EQ(r.events[1], "t = 0.8 s: no environment model takes the command 'reef_everything'");
  const auto file = dir.path() / "moth_reach_seeded.csv";
  const auto t = test::column(file, "time_s");
  const auto drive = test::column(file, "force/sail/fx_N");
  ASSERT_EQ(t.size(), drive.size());
  std::size_t before = 0, at = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 0.5 - 1e-9) before = i;
    if (at == 0 && t[i] > 0.5 + 1e-9) at = i;
  }
  // Between two steps before the command the drive moves a little; across it, it jumps.
  const double drift = std::abs(drive[before] - drive[before - 1]);
  const double jump = drive[at] - drive[before];
  EXPECT_GT(jump, 20.0 * drift + 5.0) << "drive " << drive[before] << " -> " << drive[at];
}
