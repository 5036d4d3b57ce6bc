#include "pasim/tuning/tune_loop.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "pasim/error.hpp"

namespace pasim::tuning {

LoopTuningResult tune_loop(LoopEvaluator& evaluator, const LoopTuningSettings& s,
                           const std::function<void(const LoopGeneration&)>& on_generation) {
  const SourceLocation cli;
  const std::optional<GainRange>* ranges[] = {&s.kp, &s.ki, &s.kd};
  const char* options[] = {"--kp", "--ki", "--kd"};
  std::vector<int> tuned;  // which gains are searched
  std::vector<double> lower, upper;
  std::vector<bool> logarithmic;
  for (int k = 0; k < 3; ++k) {
    if (!*ranges[k]) continue;
    const GainRange r = **ranges[k];
    if (!std::isfinite(r.min) || !std::isfinite(r.max) || !(r.min <= r.max))
      throw ConfigError(cli, fmt::format("{} {:g}:{:g}: MIN:MAX with MIN <= MAX", options[k], r.min, r.max));
    if (r.min < 0.0)
      throw ConfigError(cli, fmt::format("{} {:g}:{:g}: gains are >= 0 (the loop's sign: gives the direction)", options[k],
                                         r.min, r.max));
    const bool log = s.log_scale && r.min > 0.0;
    tuned.push_back(k);
    lower.push_back(log ? std::log10(r.min) : r.min);
    upper.push_back(log ? std::log10(r.max) : r.max);
    logarithmic.push_back(log);
  }
  if (tuned.empty()) throw ConfigError(cli, "give at least one of --kp, --ki, --kd as MIN:MAX");
  // The pid's derivative filter T_f = kd / (kp N) needs kp > 0 wherever kd > 0.
  const Gains fixed = evaluator.scenario_gains();
  const double kp_low = s.kp ? s.kp->min : fixed.kp;
  const double kd_high = s.kd ? s.kd->max : fixed.kd;
  if (kd_high > 0.0 && !(kp_low > 0.0))
    throw ConfigError(cli, "--kp: with derivative action the lowest kp must be > 0 (the derivative filter T_f = kd / (kp N) "
                           "is undefined at kp = 0)");

  const auto gains_of = [&](const std::vector<double>& x) {
    Gains g = fixed;
    double* slot[] = {&g.kp, &g.ki, &g.kd};
    for (std::size_t i = 0; i < tuned.size(); ++i) *slot[tuned[i]] = logarithmic[i] ? std::pow(10.0, x[i]) : x[i];
    return g;
  };
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const auto to_loop = [&](const DeGeneration& g) {
    return LoopGeneration{g.generation, g.evaluations, g.best_cost, g.median_cost, gains_of(g.best), seconds()};
  };
  LoopTuningResult r;
  const DeResult de = minimise_de([&](const std::vector<double>& x) { return evaluator.evaluate(gains_of(x)).cost.total(); },
                                  lower, upper, s.de, [&](const DeGeneration& g) {
                                    r.history.push_back(to_loop(g));
                                    if (on_generation) on_generation(r.history.back());
                                  });
  r.initial = r.history.front();
  r.evaluations = de.evaluations;
  r.best = evaluator.evaluate(gains_of(de.best));
  r.wall_seconds = seconds();
  return r;
}

ZieglerNicholsResult ziegler_nichols(LoopEvaluator& evaluator, UltimateGainSettings settings) {
  ZieglerNicholsResult z;
  z.ultimate = find_ultimate_gain(
      [&](double kp) {
        const Evaluation e = evaluator.evaluate(Gains{kp, 0.0, 0.0});
        return ProportionalRun{e.completed, e.time, e.error};
      },
      settings);
  if (!z.ultimate.found) return z;
  z.classic = ziegler_nichols_pid(z.ultimate.ku, z.ultimate.tu);
  z.pessen = pessen_integral_rule(z.ultimate.ku, z.ultimate.tu);
  z.classic_run = evaluator.evaluate(Gains{z.classic.kp, z.classic.ki, z.classic.kd});
  return z;
}

}  // namespace pasim::tuning
