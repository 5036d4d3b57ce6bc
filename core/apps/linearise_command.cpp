#include "linearise_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "host/boat.hpp"
#include "host/plugin_host.hpp"
#include "pasim/units.hpp"
#include "pasim/vpp/linearise.hpp"
#include "pasim/vpp/lqr.hpp"
#include "pasim/vpp/polar.hpp"

namespace fs = std::filesystem;

namespace pasim::apps {

// As given on the command line (knots, degrees, text with units).
struct LineariseOptions {
  std::string boat, rudder = "rudder", output;
  double tws_kn = 10.0, twa_deg = 90.0, foiling_height = 0.0, heel_deg = 0.0, dt = 0.05;
  double relative_step = vpp::LinearModelSpec{}.relative_step;
  bool input_rates = false;
  std::vector<std::string> balances{"surge", "sway", "heave", "pitch", "yaw"}, trims, roll_by;
  std::vector<std::string> dofs{"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::vector<std::string> states{"down", "heel", "pitch", "u", "v", "w", "p", "q", "r"};
  std::vector<std::string> inputs, q, r;
};

namespace {

std::array<bool, 6> dof_set(const std::vector<std::string>& names, const std::string& option) {
  std::array<bool, 6> set{};
  for (const auto& n : names) {
    const auto it = std::find(dof_names.begin(), dof_names.end(), n);
    if (it == dof_names.end())
      throw ConfigError(SourceLocation{}, option + " " + n + ": one of surge, sway, heave, roll, pitch, yaw");
    set[static_cast<std::size_t>(it - dof_names.begin())] = true;
  }
  return set;
}

// NAME=VALUE with units; returns the name and the SI value in `dimension(name)`.
template <class DimensionOf>
std::pair<std::string, double> weight(const std::string& text, const std::string& option, DimensionOf dimension_of) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw ConfigError(SourceLocation{}, option + " " + text + ": expected NAME=VALUE, e.g. heel=3deg");
  const std::string name = text.substr(0, eq);
  double v = 0.0;
  try {
    v = units::parse_quantity(text.substr(eq + 1), dimension_of(name));
  } catch (const units::UnitError& e) {
    throw ConfigError(SourceLocation{}, option + " " + text + ": " + e.what());
  }
  if (!(v > 0.0) || !std::isfinite(v))
    throw ConfigError(SourceLocation{}, option + " " + text + ": the largest acceptable deviation must be > 0");
  return {name, v};
}

std::string complex_text(std::complex<double> z) {
  if (z.imag() == 0.0) return fmt::format("{:+.4f}", z.real());
  return fmt::format("{:+.4f} {} {:.4f}i", z.real(), z.imag() < 0 ? '-' : '+', std::abs(z.imag()));
}

void print_modes(const std::vector<vpp::Mode>& modes) {
  std::cout << fmt::format("  {:<24} {:>9} {:>8} {:>9} {:>10}  {}\n", "eigenvalue (1/s)", "omega_n", "zeta", "period",
                           "time", "dominant states (scaled by typical size)");
  for (const auto& m : modes) {
    const std::string eig = m.oscillatory() ? complex_text(m.eigenvalue) + " (pair)" : complex_text(m.eigenvalue);
    const std::string period = m.oscillatory() ? fmt::format("{:.3f} s", m.period) : "-";
    // Time: to halve (stable) or double (unstable) the amplitude, ln 2 / |Re|.
    const std::string t = m.eigenvalue.real() == 0.0
                              ? "neutral"
                              : fmt::format("{} {:.2f} s", m.stable() ? "t1/2" : "t2", std::log(2.0) / std::abs(m.eigenvalue.real()));
    std::cout << fmt::format("  {:<24} {:>9.4f} {:>8.3f} {:>9} {:>10}  {}{}\n", eig, m.natural_frequency, m.damping_ratio,
                             period, t, m.description, m.stable() ? "" : m.eigenvalue.real() == 0.0 ? "  NEUTRAL" : "  UNSTABLE");
  }
}

}  // namespace

LineariseCommand::LineariseCommand(CLI::App& app, const std::vector<std::string>& plugin_dirs)
    : plugin_dirs_(plugin_dirs), options_(std::make_unique<LineariseOptions>()) {
  LineariseOptions& o = *options_;
  auto* c = app.add_subcommand("linearise",
                               "Linear model about the static-VPP equilibrium: open-loop modes, and with --q/--r a discrete "
                               "LQR gain file for the lqr autopilot");
  subcommand_ = c;
  c->add_option("boat", o.boat, "Boat file (boats/<class>/<class>.yaml)")->required()->check(CLI::ExistingFile);
  c->add_option("--tws", o.tws_kn, "True wind speed, knots")->capture_default_str();
  c->add_option("--twa", o.twa_deg, "True wind angle, degrees (from starboard positive)")->capture_default_str();
  c->add_option("--balance", o.balances, "Balanced DOFs of the equilibrium (as pasim vpp)")->delimiter(',')->capture_default_str();
  c->add_option("--rudder", o.rudder, "Adjustment that balances yaw")->capture_default_str();
  c->add_option("--trim", o.trims, "Held adjustment, NAME=VALUE with units (repeatable)");
  c->add_option("--roll-by", o.roll_by, "Adjustment(s) that balance roll at the held --heel (crew_y[,flat], as pasim vpp)")
      ->delimiter(',');
  c->add_option("--heel", o.heel_deg, "Held heel, degrees")->capture_default_str();
  c->add_option("--foiling-height", o.foiling_height, "Height (m) of the body origin when foiling: solve the foiling branch too")
      ->capture_default_str();
  c->add_option("--dofs", o.dofs, "DOFs free in the linear model (locked ones keep their rates, as in a run)")
      ->delimiter(',')->capture_default_str();
  c->add_option("--states", o.states, "States of the linear model: north east down heel pitch heading u v w p q r")
      ->delimiter(',')->capture_default_str();
  c->add_option("--inputs", o.inputs, "Adjustments taken as inputs (e.g. crew_y,rudder)")->delimiter(',');
  c->add_option("--q", o.q, "State weights by Bryson's rule, NAME=largest acceptable deviation (heel=3deg,p=10deg/s); "
                            "states not given are not weighted")->delimiter(',');
  c->add_option("--r", o.r, "Input weights by Bryson's rule, NAME=largest acceptable excursion (crew_y=0.3m), one per input")
      ->delimiter(',');
  c->add_flag("--input-rates", o.input_rates,
              "Design on the inputs' rates: the inputs become states (--q NAME=excursion) and their rates the inputs "
              "(--r NAME=rate, e.g. the adjustment's rate limit), so the gains respect the rate limits");
  c->add_option("--dt", o.dt, "Control period of the discrete LQR, s")->capture_default_str();
  c->add_option("--relative-step", o.relative_step, "Relative central-difference step (default eps^(1/3))")->capture_default_str();
  c->add_option("-o,--output", o.output, "LQR gain file to write (YAML; needs --inputs, --q and --r)");
}

LineariseCommand::~LineariseCommand() = default;

bool LineariseCommand::selected() const { return subcommand_->parsed(); }

int LineariseCommand::run() const {
  const LineariseOptions& o = *options_;
  host::PluginHost host;
  for (const auto& dir : plugin_dirs_) host.add_search_directory(dir);
  const auto boat = host::load_boat(o.boat);
  const auto is_adjustment = [&](const std::string& name) { return boat->adjustment_index(name) < boat->adjustments.size(); };

  // The equilibrium, solved as `pasim vpp` solves one point (both branches with a
  // foiling height; the faster sailable one).
  vpp::PolarSpec spec;
  spec.boat = o.boat;
  spec.tws = {o.tws_kn * units::knot};
  spec.twa = {o.twa_deg * units::deg};
  spec.balances = dof_set(o.balances, "--balance");
  spec.rudder = o.rudder;
  for (const auto& t : o.trims) {
    const auto eq = t.find('=');
    const std::string name = t.substr(0, eq);
    if (eq == std::string::npos || !is_adjustment(name))
      throw ConfigError(SourceLocation{}, "--trim " + t + ": expected NAME=VALUE with NAME an adjustment of " + boat->name);
    spec.trims.emplace_back(name, units::parse_quantity(t.substr(eq + 1), boat->adjustments[boat->adjustment_index(name)].dimension));
  }
  if (o.roll_by.size() > 2) throw ConfigError(SourceLocation{}, "--roll-by: at most two adjustments (e.g. crew_y,flat)");
  for (const auto& name : o.roll_by)
    if (!is_adjustment(name)) throw ConfigError(SourceLocation{}, "--roll-by " + name + ": not an adjustment of " + boat->name);
  if (!o.roll_by.empty()) {
    spec.roll_adjustment = o.roll_by[0];
    if (o.roll_by.size() == 2) spec.depower_adjustment = o.roll_by[1];
    spec.balances[vpp::roll] = true;
  }
  spec.heel = o.heel_deg * units::deg;
  spec.foiling_height = o.foiling_height;
  const auto points = vpp::compute_polar(spec, host);
  const vpp::PolarPoint& point = points.at(0);
  const vpp::EquilibriumResult& e = point.result;
  if (!e.converged || !e.within_ranges)
    throw ConfigError(SourceLocation{}, fmt::format("no sailable equilibrium at TWS {} kn, TWA {} deg: {}{}", o.tws_kn, o.twa_deg,
                                                    e.solver.message, e.within_ranges ? "" : " (outside the adjustment ranges)"));

  vpp::EquilibriumSpec es;
  es.tws = spec.tws[0];
  es.twa = spec.twa[0];
  es.balances = spec.balances;
  es.rudder = spec.rudder;
  es.roll_adjustment = spec.roll_adjustment;
  es.depower_adjustment = spec.depower_adjustment;
  es.heel = spec.heel;
  es.trims = spec.trims;
  vpp::Linearisation lin(o.boat, host, es, dof_set(o.dofs, "--dofs"));
  const vpp::OperatingPoint x0 = lin.operating_point(e);
  const auto& s = x0.state;
  std::cout << fmt::format("equilibrium '{}' at TWS {:g} kn, TWA {:g} deg ({}): {:.3f} m/s ({:.2f} kn), leeway {:.2f} deg, "
                           "heel {:.2f} deg, pitch {:.2f} deg, down {:.4f} m\n",
                           boat->name, o.tws_kn, o.twa_deg, point.mode, e.solution.speed, e.solution.speed / units::knot,
                           e.solution.leeway / units::deg, s.attitude[0] / units::deg, s.attitude[1] / units::deg,
                           s.position_ned.z());
  std::vector<std::string> adjustment_text;
  for (std::size_t i = 0; i < boat->adjustments.size(); ++i) {
    const auto& a = boat->adjustments[i];
    adjustment_text.push_back(fmt::format("{} {:.4g}{}", a.name, x0.adjustments[i] / a.unit_scale, a.unit == "1" ? "" : " " + a.unit));
  }
  std::cout << fmt::format("  adjustments: {}\n", fmt::join(adjustment_text, ", "));

  vpp::LinearModelSpec ls;
  for (const auto& name : o.states) ls.states.push_back(vpp::state_index(name));
  ls.inputs = o.inputs;
  ls.relative_step = o.relative_step;
  const vpp::LinearModel m = lin.linearise(x0, ls);
  // A kept state whose derivative is not zero is not at equilibrium (north and east
  // always: the boat sails): the linear model then drifts by that residual.
  for (Eigen::Index i = 0; i < m.residual.size(); ++i) {
    const int k = m.states[static_cast<std::size_t>(i)];
    if (std::abs(m.residual[i]) > 1e-4 * vpp::typical_size(k))
      std::cout << fmt::format("  note: {}' = {:.3g} {}/s at the operating point (not an equilibrium in it)\n",
                               m.state_names[static_cast<std::size_t>(i)], m.residual[i], vpp::state_unit(k));
  }
  Eigen::VectorXd scales(m.a.rows());  // typical sizes, for the mode descriptions
  for (Eigen::Index i = 0; i < scales.size(); ++i) scales[i] = vpp::typical_size(m.states[static_cast<std::size_t>(i)]);
  std::cout << fmt::format("open-loop modes ({} states: {}):\n", m.states.size(), fmt::join(m.state_names, ", "));
  print_modes(vpp::modes(m.a, m.state_names, scales));

  if (o.q.empty() && o.r.empty() && o.output.empty()) return 0;
  if (m.inputs.empty() || o.q.empty() || o.r.empty() || o.output.empty())
    throw ConfigError(SourceLocation{}, "an LQR gain file needs --inputs, --q, --r and -o FILE.yaml");
  if (!(o.dt > 0.0)) throw ConfigError(SourceLocation{}, "--dt must be > 0 s");
  // Bryson's rule (Bryson & Ho, "Applied Optimal Control", 1975, ch. 5): Q_ii =
  // 1 / (largest acceptable x_i)^2, R_jj = 1 / (largest acceptable u_j)^2. With
  // --input-rates the inputs are states too (weighted by --q NAME=excursion) and the
  // rates are the inputs (--r NAME=rate, e.g. the adjustment's rate limit).
  const auto p = m.b.cols();
  Eigen::MatrixXd a = m.a, b = m.b;
  std::vector<std::string> names = m.state_names;
  if (o.input_rates) {
    const vpp::RateAugmented ra = vpp::with_input_rates(m);
    a = ra.a;
    b = ra.b;
    names = ra.names;
    scales.conservativeResize(a.rows());
    for (Eigen::Index j = 0; j < p; ++j) {
      const auto& adj = boat->adjustments[m.input_indices[static_cast<std::size_t>(j)]];
      scales[m.a.rows() + j] = 0.1 * (adj.maximum - adj.minimum);
    }
  }
  const auto n = a.rows();
  const auto input_dimension = [&](const std::string& nm) { return boat->adjustments[boat->adjustment_index(nm)].dimension; };
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, n), r = Eigen::MatrixXd::Zero(p, p);
  for (const auto& text : o.q) {
    const auto [name, v] = weight(text, "--q", [&](const std::string& nm) {
      const auto it = std::find(names.begin(), names.end(), nm);
      if (it == names.end())
        throw ConfigError(SourceLocation{}, "--q " + text + ": '" + nm + "' is not one of the --states (" +
                                                fmt::format("{}", fmt::join(names, ", ")) + ")" +
                                                (o.input_rates ? "" : "; the inputs are states only with --input-rates"));
      return it - names.begin() < m.a.rows() ? vpp::state_dimension(vpp::state_index(nm)) : input_dimension(nm);
    });
    const auto i = std::find(names.begin(), names.end(), name) - names.begin();
    q(i, i) = 1.0 / (v * v);
  }
  for (const auto& text : o.r) {
    const auto [name, v] = weight(text, "--r", [&](const std::string& nm) {
      const auto it = std::find(m.inputs.begin(), m.inputs.end(), nm);
      if (it == m.inputs.end())
        throw ConfigError(SourceLocation{}, "--r " + text + ": '" + nm + "' is not one of the --inputs (" +
                                                fmt::format("{}", fmt::join(m.inputs, ", ")) + ")");
      return o.input_rates ? input_dimension(nm) / units::Dimension::time() : input_dimension(nm);
    });
    const auto j = std::find(m.inputs.begin(), m.inputs.end(), name) - m.inputs.begin();
    r(j, j) = 1.0 / (v * v);
  }
  for (Eigen::Index j = 0; j < p; ++j)
    if (r(j, j) == 0.0) throw ConfigError(SourceLocation{}, "--r: give a weight for every input (missing " + m.inputs[static_cast<std::size_t>(j)] + ")");
  vpp::LqrResult lqr;
  try {
    lqr = vpp::discrete_lqr(a, b, o.dt, q, r, names);
  } catch (const vpp::LqrError& x) {
    throw ConfigError(SourceLocation{}, x.what());
  }
  // The closed-loop modes in continuous time, log(z) / dt, for comparison.
  std::cout << fmt::format("LQR at dt {:g} s: DARE residual {:.2e} ({} doubling steps); closed-loop modes of the sampled "
                           "loop, log(z)/dt:\n", o.dt, lqr.residual, lqr.iterations);
  {
    std::vector<vpp::Mode> cl;
    const Eigen::EigenSolver<Eigen::MatrixXd> d(lqr.model.a - lqr.model.b * lqr.k);
    for (Eigen::Index k = 0; k < d.eigenvalues().size(); ++k) {
      const std::complex<double> sk = std::log(d.eigenvalues()[k]) / o.dt;
      if (sk.imag() < 0.0) continue;
      vpp::Mode mode;
      mode.eigenvalue = sk;
      mode.natural_frequency = std::abs(sk);
      mode.damping_ratio = -sk.real() / std::abs(sk);
      mode.period = sk.imag() > 0.0 ? 2.0 * M_PI / sk.imag() : 0.0;
      mode.description = vpp::dominant_states(d.eigenvectors().col(k), names, scales);
      cl.push_back(mode);
    }
    std::sort(cl.begin(), cl.end(), [](const auto& x, const auto& y) { return x.eigenvalue.real() > y.eigenvalue.real(); });
    print_modes(cl);
  }

  const fs::path out = o.output;
  vpp::write_gain_file(out, *boat, es, point.mode, m, lqr, q, r, o.input_rates);
  std::cout << fmt::format("wrote {}\n", out.string());
  return 0;
}

}  // namespace pasim::apps
