#include "tune_pid_command.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "host/plugin_host.hpp"
#include "pasim/error.hpp"
#include "pasim/tuning/tune_loop.hpp"

namespace pasim::apps {

// As given on the command line (display units of the loop, seconds).
struct TunePidOptions {
  std::string scenario, output, kp, ki, kd, set_point_step, zn_kp, cost = "iae";
  std::size_t controller = 0, loop = 0;
  tuning::DeSettings de;
  std::optional<double> penalty_error, duration;
  double record_every = 0.0;
  bool log_gains = false, no_zn = false, quiet = false;
};

namespace {

// "MIN:MAX" -> the pair; ConfigError naming the option otherwise.
std::pair<double, double> number_pair(const std::string& text, const std::string& option, const char* what) {
  const auto colon = text.find(':', 1);  // a leading '-' is a sign
  const auto number = [&](const std::string& s) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || s.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(v))
      throw ConfigError(SourceLocation{}, option + " " + text + ": expected " + what + ", two numbers (e.g. 0:0.2)");
    return v;
  };
  if (colon == std::string::npos) throw ConfigError(SourceLocation{}, option + " " + text + ": expected " + what);
  return {number(text.substr(0, colon)), number(text.substr(colon + 1))};
}

std::optional<tuning::GainRange> range(const std::string& text, const std::string& option) {
  if (text.empty()) return std::nullopt;
  const auto [lo, hi] = number_pair(text, option, "MIN:MAX");
  return tuning::GainRange{lo, hi};
}

std::string gains_text(const tuning::LoopEvaluator& ev, const tuning::Gains& g) {
  using tuning::GainTerm;
  return fmt::format("kp {}, ki {}, kd {}", ev.gain_text(GainTerm::kp, g.kp), ev.gain_text(GainTerm::ki, g.ki),
                     ev.gain_text(GainTerm::kd, g.kd));
}

std::string yaml_quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string gains_yaml(const tuning::LoopEvaluator& ev, const tuning::Gains& g) {
  using tuning::GainTerm;
  return fmt::format("kp: {}, ki: {}, kd: {}", yaml_quoted(ev.gain_text(GainTerm::kp, g.kp)),
                     yaml_quoted(ev.gain_text(GainTerm::ki, g.ki)), yaml_quoted(ev.gain_text(GainTerm::kd, g.kd)));
}

std::string evaluation_yaml(const tuning::LoopEvaluator& ev, const tuning::Evaluation& e) {
  return fmt::format("{{{}, cost: {:.9g}, integral: {:.9g}, penalty: {:.9g}, completed: {}, end_time_s: {:.6g}, stop_reason: {}}}",
                     gains_yaml(ev, e.gains), e.cost.total(), e.cost.integral, e.cost.penalty, e.completed, e.end_time,
                     yaml_quoted(e.stop_reason));
}

std::string verdict(const tuning::SweepPoint& p) {
  if (!p.completed) return "stopped";
  if (!p.oscillation.oscillating) return "settles";
  return fmt::format("{} (amplitude {:.3g}, ratio per period {:.3f}, period {:.3f} s)",
                     p.unstable ? "sustained" : "decaying", p.oscillation.amplitude, p.oscillation.ratio_per_period,
                     p.oscillation.period);
}

}  // namespace

TunePidCommand::TunePidCommand(CLI::App& app, const std::vector<std::string>& plugin_dirs)
    : plugin_dirs_(plugin_dirs), options_(std::make_unique<TunePidOptions>()) {
  TunePidOptions& o = *options_;
  auto* c = app.add_subcommand("tune-pid",
                               "Tune a pid loop (or heel_controller) of a scenario by Differential Evolution on simulated "
                               "runs (IAE/ISE with a capsize penalty), next to the Ziegler-Nichols gains");
  subcommand_ = c;
  c->add_option("scenario", o.scenario, "Scenario file with a pid or heel_controller autopilot")->required()->check(CLI::ExistingFile);
  c->add_option("--controller", o.controller, "Index of the controller in the scenario's controllers: (from 0)")->capture_default_str();
  c->add_option("--loop", o.loop, "Index of the loop in the pid's loops: (from 0)")->capture_default_str();
  c->add_option("--kp", o.kp, "Range MIN:MAX of kp, in the loop's unit (adjustment unit per measured unit, e.g. m/deg)");
  c->add_option("--ki", o.ki, "Range MIN:MAX of ki (per second more, e.g. m/deg/s); not given: the scenario's ki");
  c->add_option("--kd", o.kd, "Range MIN:MAX of kd (times a second, e.g. m*s/deg); not given: the scenario's kd");
  c->add_flag("--log-gains", o.log_gains, "Search the log10 of the gains whose MIN > 0 (ranges of several decades)");
  c->add_option("--generations", o.de.generations, "DE generations")->capture_default_str();
  c->add_option("--population", o.de.population, "DE population (at least 5)")->capture_default_str();
  c->add_option("--seed", o.de.seed, "Seed of the initial population and of the search")->capture_default_str();
  c->add_option("--variant", o.de.variant, "pagmo DE variant: 2 rand/1/exp, 7 rand/1/bin, 6 best/1/bin, ... (1-10)")
      ->capture_default_str();
  c->add_option("--F", o.de.weight, "DE differential weight F in [0, 1]")->capture_default_str();
  c->add_option("--CR", o.de.crossover, "DE crossover probability CR in [0, 1]")->capture_default_str();
  c->add_option("--set-point-step", o.set_point_step,
                "TIME:VALUE: the set-point jumps to VALUE (measured unit: deg, kn, m, deg/s) at TIME s (the excitation)");
  c->add_option("--cost", o.cost, "Integral of |e| (iae) or e^2 (ise) over the run")
      ->check(CLI::IsMember({"iae", "ise"}))->capture_default_str();
  c->add_option("--penalty-error", o.penalty_error,
                "Error (measured unit) charged per second lost and once over the whole run when a run stops; default: "
                "the bound of the quantity in a completed run (docs/tuning.md)");
  c->add_option("--duration", o.duration, "Run duration, s (default: the scenario's)");
  c->add_option("--record-every", o.record_every, "Recording interval for the cost, s (0: every step, at most 4000 samples)")
      ->capture_default_str();
  c->add_option("--zn-kp", o.zn_kp, "Range MIN:MAX (MIN > 0) of the P-only search for the ultimate gain (default: --kp)");
  c->add_flag("--no-ziegler-nichols", o.no_zn, "Skip the Ziegler-Nichols comparison");
  c->add_flag("-q,--quiet", o.quiet, "No line per generation");
  c->add_option("-o,--output", o.output, "Result file (YAML: gains in the controller's units, costs, history)")->required();
}

TunePidCommand::~TunePidCommand() = default;

bool TunePidCommand::selected() const { return subcommand_->parsed(); }

int TunePidCommand::run() const {
  const TunePidOptions& o = *options_;
  host::PluginHost host;
  for (const auto& dir : plugin_dirs_) host.add_search_directory(dir);

  tuning::LoopTuningSpec spec;
  spec.scenario = o.scenario;
  spec.controller = o.controller;
  spec.loop = o.loop;
  spec.norm = o.cost == "ise" ? tuning::ErrorNorm::squared : tuning::ErrorNorm::absolute;
  spec.penalty_error = o.penalty_error;
  spec.duration = o.duration;
  spec.record_every = o.record_every;
  if (!o.set_point_step.empty()) {
    const auto [t, v] = number_pair(o.set_point_step, "--set-point-step", "TIME:VALUE");
    spec.set_point_step = tuning::SetPointStep{t, v};
  }
  tuning::LoopTuningSettings settings;
  settings.kp = range(o.kp, "--kp");
  settings.ki = range(o.ki, "--ki");
  settings.kd = range(o.kd, "--kd");
  settings.log_scale = o.log_gains;
  settings.de = o.de;
  if (o.de.population < 5) throw ConfigError(SourceLocation{}, "--population: pagmo's DE needs at least 5");
  if (o.de.variant < 1 || o.de.variant > 10) throw ConfigError(SourceLocation{}, "--variant: 1 to 10");
  if (!(o.de.weight >= 0 && o.de.weight <= 1) || !(o.de.crossover >= 0 && o.de.crossover <= 1))
    throw ConfigError(SourceLocation{}, "--F and --CR must be in [0, 1]");
  std::optional<tuning::GainRange> zn_range = o.zn_kp.empty() ? settings.kp : range(o.zn_kp, "--zn-kp");
  if (!o.no_zn && (!zn_range || !(zn_range->min > 0.0) || !(zn_range->max > zn_range->min)))
    throw ConfigError(SourceLocation{}, "--zn-kp MIN:MAX with 0 < MIN < MAX for the ultimate-gain search (or --kp with "
                                        "MIN > 0, or --no-ziegler-nichols)");

  tuning::LoopEvaluator ev(spec, host);
  using tuning::GainTerm;
  std::cout << fmt::format("tune-pid '{}': controller {} ({}), loop {}: {} by '{}'; gains in {}, {}, {}; cost {} in {}, "
                           "a stopped run charged E = {:g} {} (docs/tuning.md); {:g} s runs\n",
                           o.scenario, o.controller, ev.autopilot(), o.loop, ev.measured(), ev.adjustment(),
                           ev.gain_unit(GainTerm::kp), ev.gain_unit(GainTerm::ki), ev.gain_unit(GainTerm::kd),
                           tuning::norm_name(ev.norm()), ev.cost_unit(), ev.penalty_error(), ev.measured_unit(),
                           ev.duration());
  const tuning::Evaluation baseline = ev.evaluate(ev.scenario_gains());
  std::cout << fmt::format("scenario's gains ({}): cost {:.6g}{} ({:.2f} s per run)\n", gains_text(ev, baseline.gains),
                           baseline.cost.total(), baseline.completed ? "" : " [" + baseline.stop_reason + "]",
                           baseline.wall_seconds);
  std::cout.flush();

  const tuning::LoopTuningResult de = tuning::tune_loop(ev, settings, [&](const tuning::LoopGeneration& g) {
    if (o.quiet) return;
    std::cout << fmt::format("  generation {:>3}/{}  {:>5} runs  best {:<12.6g} median {:<12.6g} {}  [{:.1f} s]\n",
                             g.generation, o.de.generations, g.evaluations, g.best_cost, g.median_cost,
                             gains_text(ev, g.best), g.wall_seconds);
    std::cout.flush();
  });
  std::cout << fmt::format("DE best ({} runs, {:.1f} s): {}: cost {:.6g}{} (initial population's best {:.6g}, scenario's "
                           "{:.6g})\n",
                           de.evaluations, de.wall_seconds, gains_text(ev, de.best.gains), de.best.cost.total(),
                           de.best.completed ? "" : " [" + de.best.stop_reason + "]", de.initial.best_cost,
                           baseline.cost.total());

  std::optional<tuning::ZieglerNicholsResult> zn;
  if (!o.no_zn) {
    tuning::UltimateGainSettings us;
    us.kp_min = zn_range->min;
    us.kp_max = zn_range->max;
    if (spec.set_point_step) us.window_from = spec.set_point_step->time;
    zn = tuning::ziegler_nichols(ev, us);
    std::cout << "Ziegler-Nichols, P only:\n";
    for (const auto& p : zn->ultimate.runs)
      std::cout << fmt::format("  kp {:<22} {}\n", ev.gain_text(GainTerm::kp, p.kp), verdict(p));
    if (zn->ultimate.found) {
      std::cout << fmt::format("  Ku {}, Tu {:.4g} s; classic PID {}: cost {:.6g}{}; Pessen's integral rule {}\n",
                               ev.gain_text(GainTerm::kp, zn->ultimate.ku), zn->ultimate.tu,
                               gains_text(ev, {zn->classic.kp, zn->classic.ki, zn->classic.kd}),
                               zn->classic_run->cost.total(),
                               zn->classic_run->completed ? "" : " [" + zn->classic_run->stop_reason + "]",
                               gains_text(ev, {zn->pessen.kp, zn->pessen.ki, zn->pessen.kd}));
    } else {
      std::cout << "  no ultimate gain: " << zn->ultimate.message << "\n";
    }
  }

  std::ofstream out(o.output);
  if (!out) throw ConfigError(SourceLocation{}, "-o " + o.output + ": cannot write");
  out << "# pasim tune-pid (docs/tuning.md): gains as the controller's parameters take them\n";
  out << fmt::format("scenario: {}\ncontroller: {}\nautopilot: {}\nloop: {}\nadjustment: {}\nmeasure: {}\n",
                     yaml_quoted(o.scenario), o.controller, ev.autopilot(), o.loop, yaml_quoted(ev.adjustment()),
                     ev.measured());
  out << fmt::format("gains: {{{}}}\n", gains_yaml(ev, de.best.gains));
  out << fmt::format("cost: {{value: {:.9g}, criterion: {}, unit: {}, penalty_error: {}, duration_s: {:g}}}\n",
                     de.best.cost.total(), tuning::norm_name(ev.norm()), yaml_quoted(ev.cost_unit()),
                     yaml_quoted(fmt::format("{:g} {}", ev.penalty_error(), ev.measured_unit())), ev.duration());
  if (spec.set_point_step)
    out << fmt::format("set_point_step: {{time: {:g} s, value: {:g} {}}}\n", spec.set_point_step->time,
                       spec.set_point_step->value, ev.measured_unit());
  out << "best: " << evaluation_yaml(ev, de.best) << "\n";
  out << "scenario_gains: " << evaluation_yaml(ev, baseline) << "\n";
  out << fmt::format("initial_population_best: {{{}, cost: {:.9g}}}\n", gains_yaml(ev, de.initial.best),
                     de.initial.best_cost);
  out << fmt::format("differential_evolution: {{generations: {}, population: {}, seed: {}, variant: {}, F: {:g}, CR: {:g}, "
                     "log_gains: {}, runs: {}, wall_time_s: {:.3f}}}\n",
                     o.de.generations, o.de.population, o.de.seed, o.de.variant, o.de.weight, o.de.crossover, o.log_gains,
                     de.evaluations, de.wall_seconds);
  out << "history:\n";
  for (const auto& g : de.history)
    out << fmt::format("  - {{generation: {}, runs: {}, best_cost: {:.9g}, median_cost: {:.9g}, {}, wall_time_s: {:.3f}}}\n",
                       g.generation, g.evaluations, g.best_cost, g.median_cost, gains_yaml(ev, g.best), g.wall_seconds);
  if (zn) {
    out << "ziegler_nichols:\n";
    out << fmt::format("  found: {}\n", zn->ultimate.found);
    if (zn->ultimate.found) {
      out << fmt::format("  ku: {}\n  tu_s: {:.6g}\n", yaml_quoted(ev.gain_text(GainTerm::kp, zn->ultimate.ku)),
                         zn->ultimate.tu);
      out << "  classic: " << evaluation_yaml(ev, *zn->classic_run) << "\n";
      out << fmt::format("  pessen: {{{}}}\n", gains_yaml(ev, {zn->pessen.kp, zn->pessen.ki, zn->pessen.kd}));
    } else {
      out << "  message: " << yaml_quoted(zn->ultimate.message) << "\n";
    }
    out << "  sweep:\n";
    for (const auto& p : zn->ultimate.runs)
      out << fmt::format("    - {{kp: {}, completed: {}, half_cycles: {}, amplitude: {:.6g}, ratio_per_period: {:.6g}, "
                         "period_s: {:.6g}, unstable: {}}}\n",
                         yaml_quoted(ev.gain_text(GainTerm::kp, p.kp)), p.completed, p.oscillation.half_cycles,
                         p.oscillation.amplitude, p.oscillation.ratio_per_period, p.oscillation.period, p.unstable);
  }
  std::cout << fmt::format("wrote {}\n", o.output);
  return 0;
}

}  // namespace pasim::apps
