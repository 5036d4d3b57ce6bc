// One PID loop of a scenario's controller, run with candidate gains (thesis 3.5.6,
// "PID tuning"): the scenario is loaded once, the loop's gains are replaced in the
// controller's parameter block before each run, and the run's record gives the
// loop's error e = set-point - measured over time and its cost (cost.hpp).
//
// The controller is a `pid` autopilot (one of its `loops`) or a `heel_controller`
// (its kp, ki, kd on the heel). Gains are in the loop's display units: the
// adjustment's unit per the measured quantity's unit (kp), per second more (ki),
// times a second (kd), e.g. m/deg, m/deg/s, m*s/deg for crew_y on heel.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "host/plugin_host.hpp"
#include "pasim/tuning/cost.hpp"

namespace pasim::tuning {

struct Gains {
  double kp = 0.0, ki = 0.0, kd = 0.0;  // display units (gain_unit)
};

enum class GainTerm { kp, ki, kd };

// The set-point jumps to `value` (the measured quantity's display unit) at `time` (s),
// the excitation of a step-response tuning (thesis 3.5.6: "a PID setpoint (target)
// step change").
struct SetPointStep {
  double time = 0.0;
  double value = 0.0;
};

struct LoopTuningSpec {
  std::filesystem::path scenario;
  std::size_t controller = 0;  // index in the scenario's controllers:
  std::size_t loop = 0;        // index in a pid's loops: (0 for heel_controller)
  std::optional<SetPointStep> set_point_step;
  ErrorNorm norm = ErrorNorm::absolute;
  // E of cost.hpp, in the measured unit; default: the bound the quantity cannot
  // exceed in a run that completes (docs/tuning.md), required for height/sinkage.
  std::optional<double> penalty_error;
  std::optional<double> duration;  // s, instead of the scenario's
  // Recording interval, s; 0: every step, or duration/4000 if that is coarser.
  double record_every = 0.0;
  // Where each run's record is written (and overwritten); empty: a fresh directory
  // under the system's temporary directory, removed afterwards.
  std::filesystem::path work_directory;
};

struct Evaluation {
  Gains gains;
  CostBreakdown cost;
  bool completed = true;
  double end_time = 0.0;  // s
  std::string stop_reason;
  std::vector<double> time, error;  // the record: s, measured display unit
  double wall_seconds = 0.0;
};

class LoopEvaluator {
 public:
  // Loads the scenario and checks the loop. Throws ConfigError naming the option or
  // the scenario's key.
  LoopEvaluator(const LoopTuningSpec& spec, host::PluginHost& host);
  ~LoopEvaluator();
  LoopEvaluator(const LoopEvaluator&) = delete;
  LoopEvaluator& operator=(const LoopEvaluator&) = delete;

  // Runs the scenario with these gains (the ones not tuned as given).
  Evaluation evaluate(const Gains& gains);

  const std::string& autopilot() const noexcept;    // "pid" or "heel_controller"
  const std::string& adjustment() const noexcept;   // "crew_y" (heel_controller: "level u")
  const std::string& measured() const noexcept;     // "heel"
  const std::string& measured_unit() const noexcept;  // "deg"
  // The unit of a gain as written in the controller's parameters ("m/deg").
  const std::string& gain_unit(GainTerm term) const noexcept;
  // The gains in the scenario file (0 where not given).
  const Gains& scenario_gains() const noexcept;
  // The parameter text of a gain: "0.0512 m/deg".
  std::string gain_text(GainTerm term, double value) const;
  double duration() const noexcept;       // s
  double penalty_error() const noexcept;  // measured unit
  ErrorNorm norm() const noexcept;
  // The unit of the cost: "deg*s" (IAE) or "deg^2*s" (ISE).
  std::string cost_unit() const;
  long long evaluations() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pasim::tuning
