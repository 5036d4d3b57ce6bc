// Tuning a real loop through the host (core/tuning): the test box's speed held by a
// PI on its throttle (plugins/autopilots/pid tests: T u' = -u + K throttle with
// T = 10 s, K = 5 m/s, throttle rate 0.2 /s), after a set-point step from 1 m/s to
// 3 kn. Differential Evolution improves on its initial population and on a poor gain
// set, repeats itself with the same seed, and the stop penalty puts every run that
// diverged behind every run that completed.
#include <gtest/gtest.h>

#include <algorithm>

#include "host/plugin_host.hpp"
#include "pasim/error.hpp"
#include "pasim/tuning/tune_loop.hpp"
#include "pasim/units.hpp"
#include "temp_files.hpp"

using namespace pasim;
using namespace pasim::tuning;

namespace {
const std::filesystem::path source_dir = PASIM_SOURCE_DIR;

std::filesystem::path box_scenario(const test::TempDir& dir, const std::string& stop = "",
                                   const std::string& loop_extra = "") {
  return dir.write("box_speed.yaml",
                   "name: box_speed\nboat: " + (source_dir / "boats/test_box/test_box.yaml").string() +
                       "\nenvironment: [{model: constant_wind, parameters: {tws: 0 kn}}]\n"
                       "initial: {velocity: [1 m/s, 0 m/s, 0 m/s], adjustments: {throttle: 0.2}}\n"
                       "dofs: [surge]\n"
                       "controllers:\n"
                       "  - autopilot: pid\n"
                       "    parameters:\n"
                       "      loops:\n"
                       "        - {adjustment: throttle, measure: boat_speed, setpoint: 1 m/s, kp: 1 s/m, ki: 0.1 /m,\n"
                       "           output_min: 0, output_max: 1" + loop_extra + "}\n"
                       "time: {duration: 20 s, step: 0.05 s}\n" + stop +
                       "outputs: [{sink: csv, parameters: {file: should_not_be_written.csv}}]\n");
}

LoopTuningSpec box_spec(const std::filesystem::path& scenario) {
  LoopTuningSpec spec;
  spec.scenario = scenario;
  spec.set_point_step = SetPointStep{1.0, 3.0};  // kn
  return spec;
}

LoopTuningSettings box_settings(unsigned seed) {
  LoopTuningSettings s;
  s.kp = GainRange{0.01, 3.0};  // throttle per kn
  s.ki = GainRange{0.0, 0.3};   // per kn per second
  s.de.population = 8;
  s.de.generations = 6;
  s.de.seed = seed;
  return s;
}
}  // namespace

TEST(LoopTuning, ReadsTheLoopAndItsUnits) {
  test::TempDir dir;
  host::PluginHost host({PASIM_BUILD_PLUGIN_DIR});
  LoopEvaluator ev(box_spec(box_scenario(dir)), host);
  EXPECT_EQ(ev.autopilot(), "pid");
  EXPECT_EQ(ev.adjustment(), "throttle");
  EXPECT_EQ(ev.measured(), "boat_speed");
  EXPECT_EQ(ev.measured_unit(), "kn");
  EXPECT_EQ(ev.gain_unit(GainTerm::kp), "/kn");
  EXPECT_EQ(ev.gain_unit(GainTerm::ki), "/kn/s");
  EXPECT_EQ(ev.gain_unit(GainTerm::kd), "s/kn");
  EXPECT_EQ(ev.cost_unit(), "kn*s");
  // 1 s/m is 0.514 per knot, 0.1 /m is 0.0514 per knot per second.
  EXPECT_NEAR(ev.scenario_gains().kp, units::knot, 1e-12);
  EXPECT_NEAR(ev.scenario_gains().ki, 0.1 * units::knot, 1e-12);
  // E: a completed run has |v| <= max_speed (100 m/s), so |e| <= 100 m/s + 3 kn.
  EXPECT_NEAR(ev.penalty_error(), 100.0 / units::knot + 3.0, 1e-9);
  // The scenario's gains follow the step: after 19 s the error is small, before 1 s the
  // loop sits at its old set-point, 3 kn - 1 m/s = 1.056 kn away from the new one.
  const Evaluation e = ev.evaluate(ev.scenario_gains());
  ASSERT_TRUE(e.completed) << e.stop_reason;
  EXPECT_NEAR(e.error.front(), 0.0, 1e-9);
  EXPECT_LT(std::abs(e.error.back()), 0.05);
  EXPECT_GT(e.cost.integral, 1.0);  // a 1 kn step on a loop of a few seconds
  EXPECT_EQ(e.cost.penalty, 0.0);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "should_not_be_written.csv"));
}

TEST(LoopTuning, DifferentialEvolutionImprovesAndRepeatsItself) {
  test::TempDir dir;
  host::PluginHost host({PASIM_BUILD_PLUGIN_DIR});
  LoopEvaluator ev(box_spec(box_scenario(dir)), host);
  const double poor = ev.evaluate(Gains{0.02, 0.0, 0.0}).cost.total();  // sluggish P: a large steady error
  const LoopTuningResult a = tune_loop(ev, box_settings(7));
  std::printf("box speed: poor P %.4f kn*s, initial population's best %.4f, DE best %.4f (kp %.4f /kn, ki %.4f /kn/s) "
              "after %llu runs in %.2f s\n",
              poor, a.initial.best_cost, a.best.cost.total(), a.best.gains.kp, a.best.gains.ki, a.evaluations,
              a.wall_seconds);
  EXPECT_LT(a.best.cost.total(), a.initial.best_cost);
  EXPECT_LT(a.best.cost.total(), poor);
  EXPECT_EQ(a.evaluations, 8u * 7u);  // the initial population, then 6 generations
  ASSERT_EQ(a.history.size(), 7u);
  for (std::size_t g = 1; g < a.history.size(); ++g) EXPECT_LE(a.history[g].best_cost, a.history[g - 1].best_cost);
  EXPECT_DOUBLE_EQ(a.history.back().best_cost, a.best.cost.total());  // the best, run again, costs the same
  // The same seed: the same search, to the last bit.
  const LoopTuningResult b = tune_loop(ev, box_settings(7));
  EXPECT_EQ(a.best.gains.kp, b.best.gains.kp);
  EXPECT_EQ(a.best.gains.ki, b.best.gains.ki);
  EXPECT_EQ(a.best.cost.total(), b.best.cost.total());
  for (std::size_t g = 0; g < a.history.size(); ++g) EXPECT_EQ(a.history[g].median_cost, b.history[g].median_cost);
}

TEST(LoopTuning, ARunThatStopsRanksBehindEveryRunThatCompletes) {
  // max_speed 1.56 m/s: a loop that overshoots the new set-point (1.543 m/s) by more
  // than 1 % stops as divergent, the stand-in here for a capsize.
  test::TempDir dir;
  host::PluginHost host({PASIM_BUILD_PLUGIN_DIR});
  LoopEvaluator ev(box_spec(box_scenario(dir, "stop: {max_speed: 1.56 m/s}\n")), host);
  std::vector<Evaluation> completed, stopped;
  for (double kp : {0.05, 0.3, 1.0, 3.0})
    for (double ki : {0.0, 0.05, 0.3, 1.0}) {
      Evaluation e = ev.evaluate(Gains{kp, ki, 0.0});
      (e.completed ? completed : stopped).push_back(std::move(e));
    }
  ASSERT_FALSE(completed.empty());
  ASSERT_FALSE(stopped.empty());
  double worst_completed = 0.0, best_stopped = INFINITY;
  for (const auto& e : completed) worst_completed = std::max(worst_completed, e.cost.total());
  for (const auto& e : stopped) {
    best_stopped = std::min(best_stopped, e.cost.total());
    EXPECT_NE(e.stop_reason.find("max_speed"), std::string::npos) << e.stop_reason;
    EXPECT_GT(e.cost.penalty, 0.0);
  }
  std::printf("box speed, max_speed 1.56 m/s: %zu runs completed (worst %.3f kn*s), %zu stopped (best %.3f kn*s)\n",
              completed.size(), worst_completed, stopped.size(), best_stopped);
  EXPECT_LT(worst_completed, best_stopped);
  // DE on the same box steers clear of the stopping gains.
  const LoopTuningResult r = tune_loop(ev, box_settings(3));
  EXPECT_TRUE(r.best.completed) << r.best.stop_reason;
  EXPECT_LE(r.best.cost.total(), worst_completed);
}

TEST(LoopTuning, BadRequestsAreErrorsNamingTheOption) {
  test::TempDir dir;
  host::PluginHost host({PASIM_BUILD_PLUGIN_DIR});
  const auto scenario = box_scenario(dir);
  const auto message = [&](LoopTuningSpec spec) {
    try {
      LoopEvaluator ev(spec, host);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  LoopTuningSpec spec = box_spec(scenario);
  spec.controller = 1;
  EXPECT_NE(message(spec).find("--controller 1: the scenario has 1 controller(s) (0 to 0)"), std::string::npos)
      << message(spec);
  spec = box_spec(scenario);
  spec.loop = 2;
  EXPECT_NE(message(spec).find("--loop 2: the pid has 1 loop(s)"), std::string::npos) << message(spec);
  spec = box_spec(scenario);
  spec.set_point_step = SetPointStep{25.0, 3.0};
  EXPECT_NE(message(spec).find("--set-point-step: the time must be in [0, 20) s"), std::string::npos) << message(spec);
  // A quantity the record does not hold, at the loop's measure: key.
  const auto twa = dir.write("twa.yaml", "boat: " + (source_dir / "boats/test_box/test_box.yaml").string() +
                                             "\ncontrollers:\n  - autopilot: pid\n    parameters:\n      loops:\n"
                                             "        - {adjustment: throttle, measure: twa, setpoint: 90 deg, kp: 0.1 /deg,\n"
                                             "           output_min: 0, output_max: 1}\ntime: {duration: 1 s, step: 0.05 s}\n");
  spec = box_spec(twa);
  spec.set_point_step.reset();
  const std::string m = message(spec);
  EXPECT_NE(m.find("twa.yaml:6"), std::string::npos) << m;
  EXPECT_NE(m.find("'twa' depends on the environment and is not recorded"), std::string::npos) << m;
  // Ranges: inverted, negative, and derivative action that would reach kp = 0.
  LoopEvaluator ev(box_spec(scenario), host);
  const auto range_message = [&](LoopTuningSettings s) {
    try {
      tune_loop(ev, s);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  LoopTuningSettings s;
  s.kp = GainRange{1.0, 0.5};
  EXPECT_NE(range_message(s).find("--kp 1:0.5: MIN:MAX with MIN <= MAX"), std::string::npos);
  s.kp = GainRange{-1.0, 0.5};
  EXPECT_NE(range_message(s).find("gains are >= 0"), std::string::npos);
  s.kp = GainRange{0.0, 0.5};
  s.kd = GainRange{0.0, 0.5};
  EXPECT_NE(range_message(s).find("the lowest kp must be > 0"), std::string::npos);
  EXPECT_NE(range_message(LoopTuningSettings{}).find("give at least one of --kp, --ki, --kd"), std::string::npos);
}
