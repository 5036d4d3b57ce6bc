// Controller tuning (core/tuning): one cost evaluation (a run of the scenario with
// candidate gains, its record read back and integrated) and one small Differential
// Evolution tuning, on the test box's speed loop after a set-point step (the plant of
// tests/tuning/loop_tuning_test.cpp, 20 s in steps of 0.05 s).
#include <benchmark/benchmark.h>

#include <fstream>

#include "host/plugin_host.hpp"
#include "pasim/tuning/tune_loop.hpp"

using namespace pasim;
using namespace pasim::tuning;

namespace {
const std::filesystem::path source_dir = PASIM_SOURCE_DIR;

std::filesystem::path box_scenario() {
  const auto dir = std::filesystem::temp_directory_path() / "pasim_tuning_bench";
  std::filesystem::create_directories(dir);
  const auto file = dir / "box_speed.yaml";
  std::ofstream(file) << "name: box_speed\nboat: " << (source_dir / "boats/test_box/test_box.yaml").string()
                      << "\nenvironment: [{model: constant_wind, parameters: {tws: 0 kn}}]\n"
                         "initial: {velocity: [1 m/s, 0 m/s, 0 m/s], adjustments: {throttle: 0.2}}\n"
                         "dofs: [surge]\n"
                         "controllers:\n"
                         "  - autopilot: pid\n"
                         "    parameters:\n"
                         "      loops:\n"
                         "        - {adjustment: throttle, measure: boat_speed, setpoint: 1 m/s, kp: 1 s/m, ki: 0.1 /m,\n"
                         "           output_min: 0, output_max: 1}\n"
                         "time: {duration: 20 s, step: 0.05 s}\n";
  return file;
}

LoopTuningSpec spec() {
  LoopTuningSpec s;
  s.scenario = box_scenario();
  s.set_point_step = SetPointStep{1.0, 3.0};
  return s;
}
}  // namespace

static void BM_TuningCostEvaluation(benchmark::State& state) {
  host::PluginHost host({PASIM_BUILD_PLUGIN_DIR});
  LoopEvaluator ev(spec(), host);
  for (auto _ : state) benchmark::DoNotOptimize(ev.evaluate(Gains{0.5, 0.05, 0.0}).cost.total());
  state.SetLabel("test box speed PI, 400 steps");
}
BENCHMARK(BM_TuningCostEvaluation)->Unit(benchmark::kMillisecond);

static void BM_TuningDifferentialEvolution(benchmark::State& state) {
  host::PluginHost host({PASIM_BUILD_PLUGIN_DIR});
  LoopEvaluator ev(spec(), host);
  LoopTuningSettings s;
  s.kp = GainRange{0.01, 3.0};
  s.ki = GainRange{0.0, 0.3};
  s.de.population = 8;
  s.de.generations = 5;
  for (auto _ : state) benchmark::DoNotOptimize(tune_loop(ev, s).best.cost.total());
  state.SetLabel("population 8, 5 generations: 48 runs");
}
BENCHMARK(BM_TuningDifferentialEvolution)->Unit(benchmark::kMillisecond)->Iterations(1);
