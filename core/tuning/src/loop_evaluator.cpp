#include "pasim/tuning/loop_evaluator.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "host/scenario.hpp"
#include "host/simulation.hpp"
#include "pasim/breakpoints.hpp"
#include "pasim/units.hpp"
#include "pasim/vpp/seed.hpp"

namespace pasim::tuning {

using units::Dimension;

namespace {

// A measured quantity (plugins/autopilots/control_support/README.md) as the run's
// record holds it: its channel, the factor from the channel to the display unit,
// and whether it is an angle whose errors wrap. Quantities that need the environment
// (leeway, twa, awa, aws, tws, vmg) are not in the record.
struct RecordedQuantity {
  const char* name;
  Dimension dimension;
  const char* unit;          // display unit
  std::vector<std::pair<const char*, int>> unit_terms;  // the display unit as symbols and powers
  bool circular;
  const char* channel;
  double channel_factor;     // display value = channel value * factor
};

const std::vector<RecordedQuantity>& recorded_quantities() {
  static const Dimension angle = Dimension::angle(), length = Dimension::length(), time = Dimension::time();
  static const std::vector<RecordedQuantity> q{
      {"heel", angle, "deg", {{"deg", 1}}, true, "heel_deg", 1.0},
      {"pitch", angle, "deg", {{"deg", 1}}, false, "pitch_deg", 1.0},
      {"heading", angle, "deg", {{"deg", 1}}, true, "yaw_deg", 1.0},
      {"height", length, "m", {{"m", 1}}, false, "down_m", -1.0},
      {"sinkage", length, "m", {{"m", 1}}, false, "down_m", 1.0},
      {"boat_speed", length / time, "kn", {{"kn", 1}}, false, "bsp_kn", 1.0},
      {"surge_speed", length / time, "kn", {{"kn", 1}}, false, "u_m_s", 1.0 / units::knot},
      {"roll_rate", angle / time, "deg/s", {{"deg", 1}, {"s", -1}}, false, "p_deg_s", 1.0},
      {"pitch_rate", angle / time, "deg/s", {{"deg", 1}, {"s", -1}}, false, "q_deg_s", 1.0},
      {"yaw_rate", angle / time, "deg/s", {{"deg", 1}, {"s", -1}}, false, "r_deg_s", 1.0},
  };
  return q;
}

// "m*s/deg", "/deg/s": numerator symbols, then each denominator after a '/'.
std::string unit_text(const std::vector<std::pair<std::string, int>>& terms) {
  std::vector<std::pair<std::string, int>> merged;
  for (const auto& [symbol, power] : terms) {
    const auto it = std::find_if(merged.begin(), merged.end(), [&](const auto& m) { return m.first == symbol; });
    if (it == merged.end()) merged.emplace_back(symbol, power);
    else it->second += power;
  }
  std::string num, den;
  for (const auto& [symbol, power] : merged) {
    if (power == 0) continue;
    const int n = std::abs(power);
    const std::string t = n == 1 ? symbol : fmt::format("{}^{}", symbol, n);
    if (power > 0) num += (num.empty() ? "" : "*") + t;
    else den += "/" + t;
  }
  return num + den;
}

// Wrapped into (-180, 180].
double wrap_degrees(double a) {
  a = std::remainder(a, 360.0);
  return a <= -180.0 ? a + 360.0 : a;
}

std::filesystem::path fresh_directory() {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("pasim-tune-pid-{}-{}", static_cast<long>(::getpid()), counter++);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The columns `names` of a CSV record written by the csv sink.
std::vector<std::vector<double>> read_columns(const std::filesystem::path& file, const std::vector<std::string>& names) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("tune-pid: the run wrote no record " + file.string());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) header.push_back(cell);
  }
  std::vector<std::size_t> index;
  for (const auto& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end()) throw std::runtime_error("tune-pid: the record has no channel " + n);
    index.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  const std::size_t last = *std::max_element(index.begin(), index.end());
  std::vector<std::vector<double>> columns(names.size());
  std::vector<double> row(last + 1);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const char* p = line.c_str();
    std::size_t k = 0;
    for (; k <= last; ++k) {
      char* end = nullptr;
      row[k] = std::strtod(p, &end);
      p = end;
      while (*p && *p != ',') ++p;
      if (*p != ',') break;
      ++p;
    }
    if (k < last) break;  // a truncated last line
    for (std::size_t c = 0; c < names.size(); ++c) columns[c].push_back(row[index[c]]);
  }
  return columns;
}

}  // namespace

struct LoopEvaluator::Impl {
  LoopTuningSpec spec;
  host::PluginHost& host;
  std::unique_ptr<host::ScenarioSpec> scenario;
  const ConfigNode* parameters = nullptr;  // the controller's block in the scenario's tree
  const ConfigNode* loop = nullptr;        // pid: loops[K]
  ConfigNode candidate, csv_parameters;
  std::string autopilot, adjustment, measured, measured_unit, cost_unit;
  std::array<std::string, 3> gain_units;
  std::array<double, 3> gain_scales{};  // SI of one display unit
  std::array<Dimension, 3> gain_dimensions;
  const RecordedQuantity* quantity = nullptr;
  Gains scenario_gains;
  std::vector<double> setpoint_times, setpoint_values;  // display unit
  bool setpoint_steps = false;
  double penalty_error = 0.0;
  std::filesystem::path work_directory;
  bool owns_directory = false;
  long long evaluations = 0;

  Impl(const LoopTuningSpec& s, host::PluginHost& h) : spec(s), host(h) {}
  ~Impl() {
    std::error_code ignored;
    if (owns_directory) std::filesystem::remove_all(work_directory, ignored);
  }

  double setpoint(double t) const {
    return setpoint_steps ? setpoint_values[bracket(setpoint_times, t).lower]
                          : held_linear(setpoint_times, setpoint_values, t);
  }

  ConfigNode scalar(const std::string& text, const ConfigNode& near, const std::string& key) const {
    SourceLocation at = near.where();
    at.key_path += (at.key_path.empty() ? "" : ".") + key + " (set by tune-pid)";
    return ConfigNode::make_scalar(text, at);
  }

  // The controller's parameters with these gains (and the set-point step).
  void build_candidate(const Gains& g, const std::function<std::string(GainTerm, double)>& text) {
    const auto with_gains = [&](const ConfigNode& block, bool step) {
      ConfigNode m = ConfigNode::make_map(block.where());
      for (const auto& [key, value] : block.entries()) {
        if (key == "kp" || key == "ki" || key == "kd") continue;
        if (step && (key == "setpoint" || key == "setpoint_table" || key == "setpoint_interpolation")) continue;
        m.set(key, value);
      }
      m.set("kp", scalar(text(GainTerm::kp, g.kp), block, "kp"));
      m.set("ki", scalar(text(GainTerm::ki, g.ki), block, "ki"));
      m.set("kd", scalar(text(GainTerm::kd, g.kd), block, "kd"));
      if (step) {
        if (setpoint_times.size() == 1) {
          m.set("setpoint", scalar(fmt::format("{:.12g} {}", setpoint_values[0], measured_unit), block, "setpoint"));
        } else {
          ConfigNode table = ConfigNode::make_sequence(block.where());
          for (std::size_t i = 0; i < setpoint_times.size(); ++i) {
            ConfigNode point = ConfigNode::make_map(block.where());
            point.set("time", scalar(fmt::format("{:.12g} s", setpoint_times[i]), block, "setpoint_table.time"));
            point.set("value", scalar(fmt::format("{:.12g} {}", setpoint_values[i], measured_unit), block,
                                      "setpoint_table.value"));
            table.push_back(std::move(point));
          }
          m.set("setpoint_table", std::move(table));
          m.set("setpoint_interpolation", scalar("step", block, "setpoint_interpolation"));
        }
      }
      return m;
    };
    const bool step = spec.set_point_step.has_value();
    if (autopilot == "heel_controller") {
      candidate = with_gains(*parameters, false);
      return;
    }
    ConfigNode loops = ConfigNode::make_sequence(parameters->find("loops")->where());
    const auto& items = parameters->find("loops")->items();
    for (std::size_t i = 0; i < items.size(); ++i) loops.push_back(i == spec.loop ? with_gains(items[i], step) : items[i]);
    candidate = *parameters;
    candidate.set("loops", std::move(loops));
  }
};

LoopEvaluator::LoopEvaluator(const LoopTuningSpec& spec, host::PluginHost& host)
    : impl_(std::make_unique<Impl>(spec, host)) {
  Impl& m = *impl_;
  const SourceLocation cli;
  m.scenario = host::load_scenario(spec.scenario);
  host::ScenarioSpec& sc = *m.scenario;
  if (sc.equilibrium) vpp::seed_from_equilibrium(sc, host);
  if (spec.duration) {
    if (!(*spec.duration > 0.0) || !std::isfinite(*spec.duration))
      throw ConfigError(cli, "--duration must be > 0 s");
    sc.duration = *spec.duration;
  }
  if (spec.controller >= sc.controllers.size())
    throw ConfigError(cli, fmt::format("--controller {}: the scenario has {} controller(s){}", spec.controller,
                                       sc.controllers.size(),
                                       sc.controllers.empty() ? "" : fmt::format(" (0 to {})", sc.controllers.size() - 1)));
  const host::PluginUse& use = sc.controllers[spec.controller];
  m.autopilot = use.name;
  if (m.autopilot != "pid" && m.autopilot != "heel_controller")
    throw ConfigError(use.where, fmt::format("--controller {}: tune-pid tunes a pid or heel_controller autopilot, not '{}'",
                                             spec.controller, m.autopilot));
  if (!use.parameters || !use.parameters->is_map())
    throw ConfigError(use.where, "the controller to tune has no parameters: block");
  m.parameters = use.parameters;

  std::string setpoint_text;
  const ConfigNode* setpoint_table = nullptr;
  bool steps = false;
  Dimension adjustment_dimension = Dimension::none();
  std::string adjustment_unit = "1";
  const ConfigNode* gains_block = nullptr;
  if (m.autopilot == "pid") {
    const ConfigNode* loops = m.parameters->find("loops");
    if (!loops || !loops->is_sequence()) throw ConfigError(use.where, "the pid controller has no loops: list");
    if (spec.loop >= loops->items().size())
      throw ConfigError(loops->where(), fmt::format("--loop {}: the pid has {} loop(s) (0 to {})", spec.loop,
                                                    loops->items().size(), loops->items().size() - 1));
    m.loop = &loops->items()[spec.loop];
    if (!m.loop->is_map()) m.loop->fail("a loop is a mapping {adjustment, measure, ...}");
    gains_block = m.loop;
    const auto required = [&](const char* key) -> const ConfigNode& {
      const ConfigNode* n = m.loop->find(key);
      if (!n) m.loop->fail(std::string("the loop has no ") + key + ":");
      return *n;
    };
    m.adjustment = required("adjustment").as_string();
    m.measured = required("measure").as_string();
    if (const ConfigNode* s = m.loop->find("schedule"); s && !s->as_string().empty())
      s->fail("tune-pid tunes fixed gains; this loop schedules its gains (remove schedule: and gains:)");
    if (const ConfigNode* s = m.loop->find("setpoint")) setpoint_text = s->as_string();
    setpoint_table = m.loop->find("setpoint_table");
    if (const ConfigNode* s = m.loop->find("setpoint_interpolation")) steps = s->as_string() == "step";
    const std::size_t a = sc.boat->adjustment_index(m.adjustment);
    if (a >= sc.boat->adjustments.size())
      required("adjustment").fail("'" + m.adjustment + "' is not an adjustment of " + sc.boat->name);
    adjustment_dimension = sc.boat->adjustments[a].dimension;
    adjustment_unit = sc.boat->adjustments[a].unit;
  } else {
    if (spec.loop != 0) throw ConfigError(cli, "--loop: a heel_controller has one loop (0)");
    if (spec.set_point_step)
      throw ConfigError(cli, "--set-point-step: the heel_controller's target_heel is a constant; tune a pid loop on "
                             "heel for a set-point step, or start the run off the target");
    gains_block = m.parameters;
    m.adjustment = "level u";
    m.measured = "heel";
    setpoint_text = "0 deg";
    if (const ConfigNode* s = m.parameters->find("target_heel")) setpoint_text = s->as_string();
  }

  const auto& quantities = recorded_quantities();
  const auto q = std::find_if(quantities.begin(), quantities.end(), [&](const auto& r) { return r.name == m.measured; });
  if (q == quantities.end()) {
    const ConfigNode* at = m.loop ? m.loop->find("measure") : nullptr;
    std::string names;
    for (const auto& r : quantities) names += (names.empty() ? "" : ", ") + std::string(r.name);
    throw ConfigError(at ? at->where() : use.where,
                      "tune-pid takes the loop's error from the run's record, which holds " + names + "; '" +
                          m.measured + "' depends on the environment and is not recorded");
  }
  m.quantity = &*q;
  m.measured_unit = q->unit;
  const double display_scale = units::parse_unit(q->unit).scale;

  // Gain units: the adjustment's per the measured quantity's (thesis 3.5.6 writes
  // its gains in the controller's own units), per second (ki), times a second (kd).
  {
    std::vector<std::pair<std::string, int>> base;
    if (adjustment_unit != "1" && !adjustment_unit.empty()) base.emplace_back(adjustment_unit, 1);
    for (const auto& [symbol, power] : q->unit_terms) base.emplace_back(symbol, -power);
    const Dimension kp_dimension = adjustment_dimension / q->dimension;
    const std::array<int, 3> time_power{0, -1, 1};
    for (std::size_t k = 0; k < 3; ++k) {
      auto terms = base;
      if (time_power[k] != 0) terms.emplace_back("s", time_power[k]);
      std::string text = unit_text(terms);
      const Dimension expected = kp_dimension * Dimension::time().pow(time_power[k]);
      units::Unit u;
      bool ok = false;
      try {
        u = units::parse_unit(text);
        ok = u.dimension == expected;
      } catch (const units::UnitError&) {
      }
      if (!ok) {  // an adjustment unit the simple product does not spell: SI
        text = units::si_symbol(expected);
        u = units::parse_unit(text == "1" ? "" : text);
      }
      m.gain_units[k] = text;
      m.gain_scales[k] = u.scale;
      m.gain_dimensions[k] = expected;
    }
  }
  // The gains as the scenario gives them (a bare number is SI, as for the plugin).
  {
    const char* keys[] = {"kp", "ki", "kd"};
    double* out[] = {&m.scenario_gains.kp, &m.scenario_gains.ki, &m.scenario_gains.kd};
    for (std::size_t k = 0; k < 3; ++k)
      if (const ConfigNode* n = gains_block->find(keys[k])) *out[k] = n->as_quantity(m.gain_dimensions[k]) / m.gain_scales[k];
  }

  // The set-point over time, as the controller will see it.
  if (setpoint_table && setpoint_table->is_sequence() && !setpoint_table->items().empty()) {
    if (spec.set_point_step)
      throw ConfigError(setpoint_table->where(),
                        "--set-point-step: the loop already has a setpoint_table; give one or the other");
    for (const auto& p : setpoint_table->items()) {
      const ConfigNode* t = p.is_map() ? p.find("time") : nullptr;
      const ConfigNode* v = p.is_map() ? p.find("value") : nullptr;
      if (!t || !v) p.fail("a setpoint_table point is {time, value}");
      m.setpoint_times.push_back(t->as_quantity(Dimension::time()));
      m.setpoint_values.push_back(v->as_quantity(q->dimension) / display_scale);
    }
    m.setpoint_steps = steps;
  } else {
    if (setpoint_text.empty()) throw ConfigError(gains_block->where(), "the loop has no setpoint: or setpoint_table:");
    double sp = 0.0;
    try {
      sp = units::parse_quantity(setpoint_text, q->dimension) / display_scale;
    } catch (const units::UnitError& e) {
      throw ConfigError(gains_block->where(), std::string("setpoint: ") + e.what());
    }
    m.setpoint_times = {0.0};
    m.setpoint_values = {sp};
    if (spec.set_point_step) {
      const auto& step = *spec.set_point_step;
      if (!(step.time >= 0.0) || !(step.time < sc.duration))
        throw ConfigError(cli, fmt::format("--set-point-step: the time must be in [0, {:g}) s, the run's duration",
                                           sc.duration));
      if (step.time == 0.0) {
        m.setpoint_values = {step.value};
      } else {
        m.setpoint_times = {0.0, step.time};
        m.setpoint_values = {sp, step.value};
        m.setpoint_steps = true;
      }
    }
  }

  // E: no run that completes has a larger error (docs/tuning.md).
  double largest_setpoint = 0.0;
  for (double v : m.setpoint_values) largest_setpoint = std::max(largest_setpoint, std::abs(v));
  if (spec.penalty_error) {
    if (!(*spec.penalty_error > 0.0) || !std::isfinite(*spec.penalty_error))
      throw ConfigError(cli, "--penalty-error must be > 0, in " + m.measured_unit);
    m.penalty_error = *spec.penalty_error;
  } else if (m.measured == "heel") {
    // The wrapped error is within 180 deg; a run that completes kept |heel| <= max_heel.
    m.penalty_error = sc.max_heel ? std::min(180.0, *sc.max_heel / units::deg + largest_setpoint) : 180.0;
  } else if (m.measured == "heading") {
    m.penalty_error = 180.0;
  } else if (m.measured == "pitch") {
    m.penalty_error = (sc.max_pitch ? *sc.max_pitch : units::pi / 2) / units::deg + largest_setpoint;
  } else if (m.measured == "boat_speed" || m.measured == "surge_speed") {
    m.penalty_error = sc.max_speed / units::knot + largest_setpoint;  // |v| <= max_speed or the run stops
  } else if (m.measured.ends_with("_rate")) {
    m.penalty_error = sc.max_rate / units::deg + largest_setpoint;
  } else {
    throw ConfigError(cli, "--penalty-error: give the error (in " + m.measured_unit + ") charged after a stop for '" +
                               m.measured + "', which has no bound in a run that completes");
  }
  const std::string squared = spec.norm == ErrorNorm::absolute ? m.measured_unit
                              : m.measured_unit.find('/') == std::string::npos
                                  ? m.measured_unit + "^2"
                                  : "(" + m.measured_unit + ")^2";
  m.cost_unit = squared + "*s";

  // The record: only ours (the scenario's own outputs are not written).
  if (spec.work_directory.empty()) {
    m.work_directory = fresh_directory();
    m.owns_directory = true;
  } else {
    m.work_directory = spec.work_directory;
    std::filesystem::create_directories(m.work_directory);
  }
  if (spec.record_every < 0.0) throw ConfigError(cli, "--record-every must be >= 0 s");
  double every = spec.record_every;
  if (every == 0.0 && sc.duration / sc.step > 4000.0) every = sc.duration / 4000.0;
  m.csv_parameters = load_config_text("file: tune_pid.csv\nprecision: 12\nflush_every: 100000\n", "tune-pid record");
  sc.outputs.clear();
  sc.outputs.push_back(host::OutputSpec{host::PluginUse{"csv", &m.csv_parameters, use.where}, every});

  // Load every plugin once with the scenario's own gains, so that a bad scenario
  // fails here rather than in the first candidate.
  m.build_candidate(m.scenario_gains, [this](GainTerm t, double v) { return gain_text(t, v); });
  sc.controllers[spec.controller].parameters = &m.candidate;
  host::Simulation check(sc, host);
}

LoopEvaluator::~LoopEvaluator() = default;

std::string LoopEvaluator::gain_text(GainTerm term, double value) const {
  const std::string& unit = impl_->gain_units[static_cast<std::size_t>(term)];
  return unit == "1" || unit.empty() ? fmt::format("{:.9g}", value) : fmt::format("{:.9g} {}", value, unit);
}

Evaluation LoopEvaluator::evaluate(const Gains& gains) {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  host::ScenarioSpec& sc = *m.scenario;
  m.build_candidate(gains, [this](GainTerm t, double v) { return gain_text(t, v); });
  sc.controllers[m.spec.controller].parameters = &m.candidate;
  Evaluation e;
  e.gains = gains;
  {
    host::Simulation simulation(sc, m.host);
    host::RunOptions options;
    options.output_directory = m.work_directory;
    const host::RunResult r = simulation.run(options);
    e.completed = r.summary.completed;
    e.end_time = r.summary.end_time;
    e.stop_reason = r.summary.stop_reason;
  }
  ++m.evaluations;
  auto columns = read_columns(m.work_directory / "tune_pid.csv", {"time_s", m.quantity->channel});
  e.time = std::move(columns[0]);
  const std::vector<double>& y = columns[1];
  e.error.resize(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double err = m.setpoint(e.time[i]) - y[i] * m.quantity->channel_factor;
    e.error[i] = m.quantity->circular ? wrap_degrees(err) : err;
  }
  e.cost = tracking_cost(e.time, e.error, m.spec.norm, sc.duration, e.completed ? std::nullopt : std::optional(e.end_time),
                         m.penalty_error);
  e.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return e;
}

const std::string& LoopEvaluator::autopilot() const noexcept { return impl_->autopilot; }
const std::string& LoopEvaluator::adjustment() const noexcept { return impl_->adjustment; }
const std::string& LoopEvaluator::measured() const noexcept { return impl_->measured; }
const std::string& LoopEvaluator::measured_unit() const noexcept { return impl_->measured_unit; }
const std::string& LoopEvaluator::gain_unit(GainTerm term) const noexcept {
  return impl_->gain_units[static_cast<std::size_t>(term)];
}
const Gains& LoopEvaluator::scenario_gains() const noexcept { return impl_->scenario_gains; }
double LoopEvaluator::duration() const noexcept { return impl_->scenario->duration; }
double LoopEvaluator::penalty_error() const noexcept { return impl_->penalty_error; }
ErrorNorm LoopEvaluator::norm() const noexcept { return impl_->spec.norm; }
std::string LoopEvaluator::cost_unit() const { return impl_->cost_unit; }
long long LoopEvaluator::evaluations() const noexcept { return impl_->evaluations; }

}  // namespace pasim::tuning
