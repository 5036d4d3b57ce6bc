// pasim: the one command-line program of PASim, with sub-commands.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "host/plugin_docs.hpp"
#include "host/plugin_host.hpp"
#include "host/scenario.hpp"
#include "host/simulation.hpp"
#include "pasim/vpp/polar.hpp"
#include "pasim/vpp/seed.hpp"
#include "linearise_command.hpp"
#include "tune_pid_command.hpp"

namespace fs = std::filesystem;
using namespace pasim;
using namespace pasim::host;

namespace {

// Exit codes (docs/cli.md).
constexpr int exit_ok = 0;
constexpr int exit_config_error = 1;
constexpr int exit_run_stopped = 3;

PluginHost make_host(const std::vector<std::string>& extra) {
  PluginHost host;
  for (const auto& dir : extra) host.add_search_directory(dir);
  return host;
}

void print_progress(double fraction) {
  constexpr int width = 40;
  const int filled = static_cast<int>(fraction * width);
  std::fprintf(stderr, "\r[%s%s] %3d%%", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), static_cast<int>(fraction * 100));
  if (fraction >= 1.0) std::fprintf(stderr, "\n");
}

// The options of `pasim vpp`, as given on the command line (knots, degrees, text).
struct VppOptions {
  std::string boat, rudder = "rudder", output_dir = ".", objective = "speed";
  std::vector<double> tws_kn{6, 8, 10, 12}, twa_deg;
  std::vector<std::string> balances{"surge", "sway", "heave", "pitch", "yaw"}, trims, optimise, roll_by;
  double foiling_height = 0.0, heel_deg = 0.0, max_heel_deg = 0.0;
  bool quiet = false;
};

// `pasim vpp`: the polar of a boat (static VPP, thesis eq. 3.1 and figure 3.9).
int vpp_command(const VppOptions& o, const std::vector<std::string>& plugin_dirs) {
  vpp::PolarSpec spec;
  spec.boat = o.boat;
  for (double v : o.tws_kn) spec.tws.push_back(v * units::knot);
  for (double a : o.twa_deg) spec.twa.push_back(a * units::deg);
  const auto boat = load_boat(o.boat);  // for the trims' units, and to fail early
  static const char* const names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  spec.balances = {false, false, false, false, false, false};
  for (const auto& b : o.balances) {
    const auto it = std::find(std::begin(names), std::end(names), b);
    if (it == std::end(names)) throw ConfigError(SourceLocation{}, "--balance " + b + ": one of surge, sway, heave, roll, pitch, yaw");
    spec.balances[static_cast<std::size_t>(it - std::begin(names))] = true;
  }
  spec.rudder = o.rudder;
  const auto is_adjustment = [&](const std::string& name) { return boat->adjustment_index(name) < boat->adjustments.size(); };
  for (const auto& t : o.trims) {
    const auto eq = t.find('=');
    const std::string name = t.substr(0, eq);
    if (eq == std::string::npos || !is_adjustment(name))
      throw ConfigError(SourceLocation{}, "--trim " + t + ": expected NAME=VALUE with NAME an adjustment of " + boat->name);
    spec.trims.emplace_back(name, units::parse_quantity(t.substr(eq + 1), boat->adjustments[boat->adjustment_index(name)].dimension));
  }
  spec.foiling_height = o.foiling_height;
  for (const auto& name : o.optimise)
    if (!is_adjustment(name) && name != vpp::held_heel_trim)
      throw ConfigError(SourceLocation{}, "--optimise " + name + ": not an adjustment of " + boat->name + " nor 'heel'");
  spec.optimise = o.optimise;
  spec.maximise_vmg = o.objective == "vmg";
  if (o.roll_by.size() > 2)
    throw ConfigError(SourceLocation{}, "--roll-by: at most two adjustments, the crew's and then the sail's depower (e.g. crew_y,flat)");
  for (const auto& name : o.roll_by) {
    if (!is_adjustment(name)) throw ConfigError(SourceLocation{}, "--roll-by " + name + ": not an adjustment of " + boat->name);
    if (std::find(o.optimise.begin(), o.optimise.end(), name) != o.optimise.end())
      throw ConfigError(SourceLocation{}, "--roll-by " + name + ": it balances roll, so it cannot also be in --optimise");
  }
  if (!o.roll_by.empty()) {
    spec.roll_adjustment = o.roll_by[0];
    if (o.roll_by.size() == 2) spec.depower_adjustment = o.roll_by[1];
    spec.balances[3] = true;
  }
  spec.heel = o.heel_deg * units::deg;
  spec.max_heel = o.max_heel_deg * units::deg;
  PluginHost host = make_host(plugin_dirs);
  const auto points = vpp::compute_polar(spec, host, !o.quiet && isatty(STDERR_FILENO) ? print_progress : nullptr);
  fs::create_directories(o.output_dir);
  const fs::path csv = fs::path(o.output_dir) / (boat->name + "_polar.csv");
  const fs::path svg = fs::path(o.output_dir) / (boat->name + "_polar.svg");
  const fs::path png = fs::path(o.output_dir) / (boat->name + "_polar.png");
  vpp::write_polar_csv(points, csv);
  vpp::write_polar_plots(points, boat->name + " polar", svg, png);
  std::size_t failed = 0;
  for (const auto& p : points) {
    if (p.result.converged && p.result.within_ranges) continue;
    ++failed;
    std::cout << fmt::format("  {}: TWS {:.1f} kn, TWA {:.0f} deg ({}): {}\n",
                             p.result.converged ? "outside the adjustment ranges or the heel limit" : "not converged", p.tws / units::knot,
                             p.twa / units::deg, p.mode, p.result.solver.message);
  }
  std::cout << fmt::format("vpp '{}': {} points, {} converged, {} not; wrote {}, {} and {}\n", boat->name,
                           points.size(), points.size() - failed, failed, csv.string(), svg.string(), png.string());
  return exit_ok;
}

int run_command(const std::string& scenario_file, const std::string& output_dir, bool quiet,
                const std::vector<std::string>& plugin_dirs) {
  const auto scenario = load_scenario(scenario_file);
  PluginHost host = make_host(plugin_dirs);
  if (scenario->equilibrium) {
    const vpp::EquilibriumResult e = vpp::seed_from_equilibrium(*scenario, host);
    std::cout << fmt::format("initial state from the static VPP: {:.3f} m/s, leeway {:.2f} deg, sinkage {:.4f} m, "
                             "heel {:.2f} deg, pitch {:.2f} deg ({} iterations)\n",
                             e.solution.speed, e.solution.leeway / units::deg, e.solution.sinkage,
                             e.solution.heel / units::deg, e.solution.pitch / units::deg, e.solver.iterations);
  }
  Simulation simulation(*scenario, host);
  fs::create_directories(output_dir);
  RunOptions options;
  options.output_directory = output_dir;
  if (!quiet && isatty(STDERR_FILENO)) options.progress = print_progress;
  const RunResult r = simulation.run(options);
  const RigidBodyState& s = r.final_state;
  const double simulated = r.summary.end_time;
  std::cout << fmt::format("run '{}' ({}): {}\n", scenario->name, scenario->boat->name, r.summary.stop_reason)
            << fmt::format("  simulated {:.3f} s in {} steps of {:g} s, wall time {:.3f} s ({:.0f}x real time)\n",
                           simulated, r.summary.steps, scenario->step, r.wall_seconds,
                           r.wall_seconds > 0 ? simulated / r.wall_seconds : 0.0)
            << fmt::format("  integrator {}, {} elements, {} samples recorded", scenario->integrator.name,
                           simulation.element_count(), r.samples_recorded);
  if (scenario->mode == RunMode::realtime) std::cout << fmt::format(", {} real-time overruns", r.overruns);
  std::cout << "\n"
            << fmt::format("  final: position NED [{:.3f}, {:.3f}, {:.3f}] m, heel {:.2f} deg, pitch {:.2f} deg, "
                           "u {:.3f} m/s\n",
                           s.position_ned.x(), s.position_ned.y(), s.position_ned.z(), s.attitude[0] / units::deg,
                           s.attitude[1] / units::deg, s.velocity_body.x());
  return r.summary.completed ? exit_ok : exit_run_stopped;
}

int check_command(const std::string& file, const std::vector<std::string>& plugin_dirs) {
  const ConfigNode tree = load_config_file(file);
  PluginHost host = make_host(plugin_dirs);
  if (detect_file_kind(tree) == FileKind::boat) {
    auto scenario = scenario_for_boat(load_boat(tree, file));
    Simulation simulation(*scenario, host);
    std::cout << fmt::format("{}: boat '{}' is valid: {} mass parts, {} adjustments, {} elements ({}), integrator {}\n",
                             file, scenario->boat->name, scenario->boat->parts.size(),
                             scenario->boat->adjustments.size(), simulation.element_count(),
                             fmt::join(simulation.evaluation_order(), ", "), scenario->integrator.name);
  } else {
    const auto scenario = load_scenario(file);
    Simulation simulation(*scenario, host);
    std::cout << fmt::format("{}: scenario '{}' is valid: boat '{}', {:g} s in steps of {:g} s, integrator {}, "
                             "{} environment models, {} controllers, {} outputs\n",
                             file, scenario->name, scenario->boat->name, scenario->duration, scenario->step,
                             scenario->integrator.name, scenario->environment.size(), scenario->controllers.size(),
                             scenario->outputs.size());
  }
  return exit_ok;
}

int plugins_command(const std::string& describe, const std::string& kind_filter, const std::string& markdown_dir,
                    const std::vector<std::string>& plugin_dirs) {
  PluginHost host = make_host(plugin_dirs);
  if (!markdown_dir.empty()) {
    const int pages = write_plugin_docs(host, markdown_dir);
    std::cout << fmt::format("wrote {} plugin pages and index.md to {}\n", pages, markdown_dir);
    return exit_ok;
  }
  if (!describe.empty()) {
    if (describe.size() > 3 && describe.ends_with(".so")) {
      std::cout << describe_plugin(*host.open_file(describe, SourceLocation{}));
      return exit_ok;
    }
    // NAME or KIND/NAME
    std::optional<PluginKind> kind;
    std::string name = describe;
    if (const auto slash = describe.find('/'); slash != std::string::npos) {
      kind = kind_from_name(describe.substr(0, slash));
      if (!kind) throw PluginError("unknown plugin kind '" + describe.substr(0, slash) + "'");
      name = describe.substr(slash + 1);
    }
    int shown = 0;
    for (const auto& pf : host.discover()) {
      if (pf.shadowed || pf.name != name || (kind && pf.kind != *kind)) continue;
      if (shown++) std::cout << "\n";
      std::cout << describe_plugin(*host.open(pf.kind, pf.name, SourceLocation{}));
    }
    if (!shown) throw PluginError("no plugin named '" + describe + "' on the plugin search path (see pasim plugins)");
    return exit_ok;
  }
  std::cout << "plugin search path:\n";
  for (const auto& d : host.search_path()) std::cout << "  " << d.string() << "\n";
  std::cout << "\n";
  for (const auto& pf : host.discover()) {
    if (!kind_filter.empty() && kind_name(pf.kind) != kind_filter) continue;
    std::string summary;
    try {
      summary = host.open(pf.kind, pf.name, SourceLocation{})->info->summary;
    } catch (const std::exception& e) {
      summary = std::string("(cannot load: ") + e.what() + ")";
    }
    std::cout << fmt::format("  {:<12} {:<28} {}{}\n", kind_name(pf.kind), pf.name, summary,
                             pf.shadowed ? "  [shadowed by an earlier directory]" : "");
  }
  return exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"PASim: real-time 6-DOF dynamic VPP and sailing yacht simulator"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success; 1 configuration or plugin error (file:line:column: key: message);\n"
      "2 command-line usage error; 3 the run stopped on an event (capsize, divergence), record kept.\n"
      "Plugins are searched beside pasim (<bin>/../lib/pasim/plugins), then in PASIM_PLUGIN_PATH,\n"
      "then --plugin-path and the boat file's plugin_paths:.");
  std::vector<std::string> plugin_dirs;
  app.add_option("--plugin-path", plugin_dirs, "Extra plugin directory, searched after PASIM_PLUGIN_PATH (repeatable)")
      ->type_name("DIR");

  auto* run = app.add_subcommand("run", "Run a scenario in the time domain and record it");
  std::string scenario_file, output_dir = ".";
  bool quiet = false;
  run->add_option("scenario", scenario_file, "Scenario file (scenarios/*.yaml)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output-dir", output_dir, "Directory for the recorded files (created if needed)")
      ->capture_default_str();
  run->add_flag("-q,--quiet", quiet, "No progress bar");

  auto* check = app.add_subcommand("check", "Validate a boat or scenario file and load its plugins, without running");
  std::string check_file;
  check->add_option("file", check_file, "Boat file (boats/<class>/<class>.yaml) or scenario file")->required();

  auto* plugins = app.add_subcommand("plugins", "List the plugins on the search path, or describe one");
  std::string describe, kind_filter, markdown_dir;
  plugins->add_option("--describe", describe, "Describe a plugin: NAME, KIND/NAME or a .so file")
      ->type_name("NAME");
  plugins->add_option("--kind", kind_filter, "List only this kind")
      ->check(CLI::IsMember({"force", "integrator", "autopilot", "washout", "platform", "driver", "environment", "sink"}));
  plugins->add_option("--markdown", markdown_dir, "Write the plugin reference pages (docs/plugins) to DIR")
      ->type_name("DIR");

  auto* vpp = app.add_subcommand("vpp", "Static VPP: solve the boat's equilibria over TWS and TWA, write the polar");
  VppOptions vo;
  for (int a = 40; a <= 170; a += 10) vo.twa_deg.push_back(a);
  vpp->add_option("boat", vo.boat, "Boat file (boats/<class>/<class>.yaml)")->required()->check(CLI::ExistingFile);
  vpp->add_option("--tws", vo.tws_kn, "True wind speeds, knots")->delimiter(',')->capture_default_str();
  vpp->add_option("--twa", vo.twa_deg, "True wind angles, degrees")->delimiter(',')->capture_default_str();
  vpp->add_option("--balance", vo.balances, "Balanced DOFs (surge sway heave roll pitch yaw); the others are held")
      ->delimiter(',')->capture_default_str();
  vpp->add_option("--rudder", vo.rudder, "Adjustment that balances yaw")->capture_default_str();
  vpp->add_option("--trim", vo.trims, "Held adjustment, NAME=VALUE with units (e.g. crew_x=-0.35m; repeatable)");
  vpp->add_option("--foiling-height", vo.foiling_height,
                  "Height (m) of the body origin when foiling: also solve the foiling branch (0: displacement only)")
      ->capture_default_str();
  vpp->add_option("--roll-by", vo.roll_by,
                  "Adjustment that balances roll with the heel held at --heel (e.g. crew_y); a second one (crew_y,flat) "
                  "depowers the sail once the first is at the end of its range")
      ->delimiter(',');
  vpp->add_option("--heel", vo.heel_deg, "Held heel, degrees (positive to starboard)")->capture_default_str();
  vpp->add_option("--max-heel", vo.max_heel_deg, "Heel limit, degrees: a point heeled beyond it is not sailable (0: none)")
      ->capture_default_str();
  vpp->add_option("--optimise", vo.optimise,
                  "Trims chosen within their ranges at each point (NLopt BOBYQA); 'heel' is the held heel, within "
                  "+-max-heel (with --roll-by)")
      ->delimiter(',');
  vpp->add_option("--objective", vo.objective, "What --optimise maximises")
      ->check(CLI::IsMember({"speed", "vmg"}))
      ->capture_default_str();
  vpp->add_option("-o,--output-dir", vo.output_dir, "Directory for <boat>_polar.csv, .svg and .png")->capture_default_str();
  vpp->add_flag("-q,--quiet", vo.quiet, "No progress bar");

  const apps::LineariseCommand linearise(app, plugin_dirs);
  const apps::TunePidCommand tune_pid(app, plugin_dirs);
  app.add_subcommand("version", "Print the PASim version and plugin API version");

  CLI11_PARSE(app, argc, argv);

  try {
    if (*run) return run_command(scenario_file, output_dir, quiet, plugin_dirs);
    if (*vpp)
      return vpp_command(vo, plugin_dirs);
    if (linearise.selected()) return linearise.run();
    if (tune_pid.selected()) return tune_pid.run();
    if (*check) return check_command(check_file, plugin_dirs);
    if (*plugins) return plugins_command(describe, kind_filter, markdown_dir, plugin_dirs);
    std::cout << "pasim " << PASIM_VERSION << " (plugin API " << PASIM_API_VERSION << ")\n";
    return exit_ok;
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
  return exit_config_error;
}
