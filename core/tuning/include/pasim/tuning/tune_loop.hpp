// Tuning one loop of a scenario (`pasim tune-pid`, docs/tuning.md): its gains by
// Differential Evolution within bounds, and the Ziegler-Nichols gains from a P-only
// search for the ultimate gain, both scored by the same cost (cost.hpp).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "pasim/tuning/differential_evolution.hpp"
#include "pasim/tuning/loop_evaluator.hpp"
#include "pasim/tuning/ziegler_nichols.hpp"

namespace pasim::tuning {

struct GainRange {
  double min = 0.0, max = 0.0;  // display units
};

struct LoopTuningSettings {
  // The gains searched; a gain without a range keeps the scenario's value.
  std::optional<GainRange> kp, ki, kd;
  // Search log10 of the gains with a range above 0 (gains spanning decades).
  bool log_scale = false;
  DeSettings de;
};

struct LoopGeneration {
  unsigned generation = 0;
  unsigned long long evaluations = 0;
  double best_cost = 0.0, median_cost = 0.0;
  Gains best;
  double wall_seconds = 0.0;  // since the start
};

struct LoopTuningResult {
  Evaluation best;               // the best gains, run again (its record)
  LoopGeneration initial;        // the best of the random initial population
  std::vector<LoopGeneration> history;
  unsigned long long evaluations = 0;
  double wall_seconds = 0.0;
};

// Throws ConfigError (naming --kp, --ki, --kd) for an empty or inverted range, no
// range at all, or a range the controller would reject (kd without kp).
LoopTuningResult tune_loop(LoopEvaluator& evaluator, const LoopTuningSettings& settings,
                           const std::function<void(const LoopGeneration&)>& on_generation = {});

struct ZieglerNicholsResult {
  UltimateGain ultimate;
  PidRule classic, pessen;   // display units of the loop
  std::optional<Evaluation> classic_run;  // the classic gains' run and cost
};

// The P-only search (ki = kd = 0) over [kp_min, kp_max] of the loop; the set-point step
// (if any) starts the analysed window. Runs the classic gains when Ku was found.
ZieglerNicholsResult ziegler_nichols(LoopEvaluator& evaluator, UltimateGainSettings settings);

}  // namespace pasim::tuning
