#include "pasim/vpp/linearise.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <fstream>
#include <set>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "host/rigid_body.hpp"
#include "host/scenario.hpp"
#include "host/simulation.hpp"
#include "pasim/vpp/lqr.hpp"

namespace pasim::vpp {

int state_index(std::string_view name) {
  if (const auto index = find_state(name)) return *index;
  throw ConfigError(SourceLocation{}, fmt::format("unknown state '{}': one of {}", name, fmt::join(state_names, ", ")));
}

double typical_size(int index) {
  static constexpr double sizes[] = {0.1, 0.05, 1.0, 0.1};  // m, rad, m/s, rad/s
  return sizes[index / 3];
}

std::string dominant_states(const Eigen::VectorXcd& vector, const std::vector<std::string>& names,
                            const Eigen::VectorXd& scales) {
  Eigen::VectorXd size(vector.size());
  for (Eigen::Index i = 0; i < size.size(); ++i) size[i] = std::abs(vector[i]) / scales[i];
  const double largest = size.size() ? size.maxCoeff() : 0.0;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(size.size()));
  for (Eigen::Index i = 0; i < size.size(); ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return size[i] > size[j]; });
  std::vector<std::string> parts;
  for (Eigen::Index i : order) {
    if (!(largest > 0.0) || size[i] < 0.3 * largest || parts.size() == 3) break;
    parts.push_back(fmt::format("{} {:.2f}", names[static_cast<std::size_t>(i)], size[i] / largest));
  }
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::vector<Mode> modes(const Eigen::MatrixXd& a, const std::vector<std::string>& names,
                        const Eigen::VectorXd& scales) {
  std::vector<Mode> out;
  if (a.rows() == 0) return out;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(a);
  if (solver.info() != Eigen::Success) throw std::runtime_error("modes: the eigenvalue iteration did not converge");
  const Eigen::VectorXcd& values = solver.eigenvalues();
  const Eigen::MatrixXcd vectors = solver.eigenvectors();
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    const std::complex<double> l = values[k];
    if (l.imag() < 0.0) continue;  // the conjugate of a reported one
    Mode m;
    m.eigenvalue = l;
    m.eigenvector = vectors.col(k);
    m.natural_frequency = std::abs(l);
    m.damping_ratio = m.natural_frequency > 0.0 ? -l.real() / m.natural_frequency : 0.0;
    m.period = l.imag() > 0.0 ? 2.0 * std::numbers::pi / l.imag() : 0.0;
    m.time_constant = l.real() != 0.0 ? -1.0 / l.real() : std::numeric_limits<double>::infinity();
    m.description = dominant_states(m.eigenvector, names, scales);
    out.push_back(std::move(m));
  }
  std::sort(out.begin(), out.end(), [](const Mode& p, const Mode& q) { return p.eigenvalue.real() > q.eigenvalue.real(); });
  return out;
}

Linearisation::Linearisation(const std::filesystem::path& boat_file, host::PluginHost& host,
                             const EquilibriumSpec& spec, std::array<bool, 6> free_dofs)
    : spec_(spec) {
  // The wind as the static VPP blows it (core/vpp/src/equilibrium.cpp): from the
  // heading 0 plus the TWA, constant_wind's direction being where it comes from.
  scenario_ = host::scenario_for_boat(host::load_boat(boat_file));
  scenario_->tree = load_config_text(fmt::format("parameters: {{tws: {} m/s, twd: {} rad}}\n", spec_.tws, spec_.twa),
                                     boat_file.string() + " (linearisation wind)");
  scenario_->environment.push_back(host::PluginUse{"constant_wind", scenario_->tree.find("parameters"), {}});
  scenario_->free_dofs = free_dofs;
  const host::BoatSpec& b = *scenario_->boat;
  for (const auto& [name, value] : spec_.trims) {
    const std::size_t i = b.adjustment_index(name);
    if (i >= b.adjustments.size())
      throw ConfigError(SourceLocation::in_file(boat_file), "the boat has no adjustment '" + name + "' to trim");
    scenario_->initial_adjustments.emplace_back(i, value);
  }
  simulation_ = std::make_unique<host::Simulation>(*scenario_, host);
  held_ = simulation_->adjustments();
}

Linearisation::~Linearisation() = default;

const host::BoatSpec& Linearisation::boat() const { return *scenario_->boat; }

OperatingPoint Linearisation::operating_point(const EquilibriumResult& result) const {
  OperatingPoint p{result.state, held_};
  const host::BoatSpec& b = boat();
  const auto set = [&](const std::string& name, double value) {
    const std::size_t i = b.adjustment_index(name);
    if (!name.empty() && i < b.adjustments.size() && std::isfinite(value)) p.adjustments[i] = value;
  };
  if (spec_.balances[yaw]) set(spec_.rudder, result.solution.rudder);
  if (spec_.balances[roll]) set(spec_.roll_adjustment, result.solution.roll_trim);
  if (result.depowered) set(spec_.depower_adjustment, result.solution.depower_trim);
  return p;
}

Eigen::VectorXd Linearisation::derivative(const OperatingPoint& point) {
  simulation_->set_adjustments(point.adjustments);
  Eigen::VectorXd x(host::rigid_body_state_size), x_dot(host::rigid_body_state_size);
  host::pack(point.state, x);
  simulation_->equations().derivative(0.0, x, x_dot);
  return x_dot;
}

LinearModel Linearisation::linearise(const OperatingPoint& point, const LinearModelSpec& spec) {
  const host::BoatSpec& b = boat();
  if (spec.states.empty()) throw ConfigError(SourceLocation{}, "linearise: give at least one state");
  if (point.adjustments.size() != b.adjustments.size())
    throw ConfigError(SourceLocation::in_file(b.file), "linearise: the operating point needs one value per adjustment");
  LinearModel m;
  m.point = point;
  std::set<int> seen_states;
  for (int s : spec.states) {
    if (s < 0 || s >= static_cast<int>(state_names.size()))
      throw ConfigError(SourceLocation{}, fmt::format("linearise: state index {} outside 0..11", s));
    if (!seen_states.insert(s).second)
      throw ConfigError(SourceLocation{}, fmt::format("linearise: state '{}' given twice", state_names[static_cast<std::size_t>(s)]));
    m.states.push_back(s);
    m.state_names.emplace_back(state_names[static_cast<std::size_t>(s)]);
  }
  std::set<std::string> seen_inputs;
  for (const auto& name : spec.inputs) {
    const std::size_t i = b.adjustment_index(name);
    if (i >= b.adjustments.size()) {
      std::vector<std::string> names;
      for (const auto& a : b.adjustments) names.push_back(a.name);
      throw ConfigError(SourceLocation::in_file(b.file), fmt::format("linearise: the boat '{}' has no adjustment '{}' (it has: {})",
                                                                     b.name, name, fmt::join(names, ", ")));
    }
    if (!seen_inputs.insert(name).second)
      throw ConfigError(SourceLocation{}, "linearise: input '" + name + "' given twice");
    m.inputs.push_back(name);
    m.input_indices.push_back(i);
  }
  const auto n = static_cast<Eigen::Index>(m.states.size());
  const auto p = static_cast<Eigen::Index>(m.inputs.size());
  Eigen::VectorXd x0(host::rigid_body_state_size);
  host::pack(point.state, x0);
  m.x0.resize(n);
  m.u0.resize(p);
  for (Eigen::Index i = 0; i < n; ++i) m.x0[i] = x0[m.states[static_cast<std::size_t>(i)]];
  for (Eigen::Index j = 0; j < p; ++j) m.u0[j] = point.adjustments[m.input_indices[static_cast<std::size_t>(j)]];

  const auto kept = [&](const Eigen::VectorXd& full) {
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) r[i] = full[m.states[static_cast<std::size_t>(i)]];
    return r;
  };
  m.residual = kept(derivative(point));
  m.a.resize(n, n);
  m.b.resize(n, p);
  // Central differences, h = eps^(1/3) max(|x|, typ) (Dennis & Schnabel sec. 5.6), with
  // the step rounded so that (x + h) - x is exactly h: the quotient divides by the
  // step actually taken.
  const auto step_for = [&](double value, double typical) {
    const double h = spec.relative_step * std::max(std::abs(value), typical);
    const volatile double t = value + h;
    return t - value;
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    const int s = m.states[static_cast<std::size_t>(j)];
    const double h = step_for(x0[s], typical_size(s));
    Eigen::VectorXd xp = x0, xm = x0;
    xp[s] += h;
    xm[s] -= h;
    OperatingPoint plus{host::unpack(xp), point.adjustments}, minus{host::unpack(xm), point.adjustments};
    m.a.col(j) = (kept(derivative(plus)) - kept(derivative(minus))) / (2.0 * h);
  }
  for (Eigen::Index j = 0; j < p; ++j) {
    const std::size_t k = m.input_indices[static_cast<std::size_t>(j)];
    const auto& adj = b.adjustments[k];
    // Typical size of an input: a hundredth of its range.
    const double h = step_for(point.adjustments[k], std::max(0.01 * (adj.maximum - adj.minimum), 1e-6));
    OperatingPoint plus = point, minus = point;
    plus.adjustments[k] += h;
    minus.adjustments[k] -= h;
    m.b.col(j) = (kept(derivative(plus)) - kept(derivative(minus))) / (2.0 * h);
  }
  simulation_->set_adjustments(point.adjustments);
  return m;
}

RateAugmented with_input_rates(const LinearModel& model) {
  const Eigen::Index n = model.a.rows(), p = model.b.cols();
  RateAugmented r;
  r.a = Eigen::MatrixXd::Zero(n + p, n + p);
  r.a.topLeftCorner(n, n) = model.a;
  r.a.topRightCorner(n, p) = model.b;
  r.b = Eigen::MatrixXd::Zero(n + p, p);
  r.b.bottomRows(p) = Eigen::MatrixXd::Identity(p, p);
  r.names = model.state_names;
  r.names.insert(r.names.end(), model.inputs.begin(), model.inputs.end());
  return r;
}

namespace {
std::string yaml_row(const Eigen::MatrixXd& m, Eigen::Index row) {
  std::vector<std::string> v;
  for (Eigen::Index j = 0; j < m.cols(); ++j) v.push_back(fmt::format("{:.10g}", m(row, j)));
  return fmt::format("[{}]", fmt::join(v, ", "));
}

std::string complex_text(std::complex<double> z) {
  if (z.imag() == 0.0) return fmt::format("{:+.6f}", z.real());
  return fmt::format("{:+.6f} {} {:.6f}i", z.real(), z.imag() < 0 ? '-' : '+', std::abs(z.imag()));
}
}  // namespace

void write_gain_file(const std::filesystem::path& file, const host::BoatSpec& boat, const EquilibriumSpec& spec,
                     const std::string& mode, const LinearModel& model, const LqrResult& lqr, const Eigen::MatrixXd& q,
                     const Eigen::MatrixXd& r, bool input_rates) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream f(file);
  if (!f) throw ConfigError(SourceLocation::in_file(file.string()), "cannot write the gain file");
  double mass = 0.0;
  for (const auto& part : boat.parts) mass += part.mass;
  f << "# Discrete LQR gains written by `pasim linearise` (docs/control.md): u = u0 - K (x - x0)\n"
    << "# on the states below (angles wrapped), every dt, for the lqr autopilot. SI units.\n";
  f << fmt::format("boat: {}\nboat_mass: {:.6g} kg\n", boat.name, mass);
  f << fmt::format("tws: {:.10g} m/s\ntwa: {:.10g} rad\nmode: {}\ndt: {:.10g} s\n", spec.tws, spec.twa, mode, lqr.model.dt);
  if (input_rates) f << "# u' = -K [x - x0; u - u0]: K's columns are the states, then the inputs\ninput_rates: true\n";
  f << "states:\n";
  for (Eigen::Index i = 0; i < model.x0.size(); ++i)
    f << fmt::format("  - {{name: {}, x0: {:.10g}, unit: {}}}\n", model.state_names[static_cast<std::size_t>(i)], model.x0[i],
                     state_unit(model.states[static_cast<std::size_t>(i)]));
  f << "inputs:\n";
  for (Eigen::Index j = 0; j < model.u0.size(); ++j) {
    const auto& a = boat.adjustments[model.input_indices[static_cast<std::size_t>(j)]];
    f << fmt::format("  - {{name: {}, u0: {:.10g}, range: [{:.10g}, {:.10g}], unit: {}}}\n", a.name, model.u0[j], a.minimum,
                     a.maximum, units::si_symbol(a.dimension));
  }
  f << "# K: one row per input, one column per state (input SI unit per state SI unit)\nk:\n";
  for (Eigen::Index j = 0; j < lqr.k.rows(); ++j) f << "  - " << yaml_row(lqr.k, j) << "\n";
  f << "# For reference: the weights and the sampled closed loop's eigenvalues z\nq_diagonal: "
    << yaml_row(q.diagonal().transpose(), 0) << "\nr_diagonal: " << yaml_row(r.diagonal().transpose(), 0) << "\n";
  std::vector<std::string> z;
  for (Eigen::Index k = 0; k < lqr.closed_loop.size(); ++k) z.push_back(fmt::format("\"{}\"", complex_text(lqr.closed_loop[k])));
  f << fmt::format("closed_loop_z: [{}]\n", fmt::join(z, ", "));
}

}  // namespace pasim::vpp
