// Polar diagrams (thesis figure 3.9): the equilibrium speed of a boat over a grid of
// true wind speeds and angles, each point solved on the displacement branch and, for a
// foiler, on the foiling branch (thesis 3.3.1: the two sailing modes are solved
// separately and the faster one is the boat's), with warm starts along each TWS.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "pasim/vpp/equilibrium.hpp"

namespace pasim::vpp {

struct PolarSpec {
  std::filesystem::path boat;
  std::vector<double> tws;  // m/s
  std::vector<double> twa;  // rad
  std::array<bool, 6> balances{true, true, true, false, true, true};
  std::string rudder;
  std::string roll_adjustment;  // balances roll with the heel held at `heel` (empty: heel solves roll)
  std::string depower_adjustment;  // balances roll once the crew is at its end (empty: none)
  double heel = 0.0;
  double max_heel = 0.0;  // rad, heel limit of a sailable point (0: none)
  std::vector<std::pair<std::string, double>> trims;
  double foiling_height = 0.0;  // m, body origin above the waterline when foiling (0: no foiling branch)
  std::vector<std::string> optimise;  // trims chosen at each point to maximise `objective`
  bool maximise_vmg = false;          // false: boat speed
};

struct PolarPoint {
  double tws = 0.0, twa = 0.0;
  std::string mode;  // "displacement" or "foiling"
  EquilibriumResult result;
  std::vector<std::pair<std::string, double>> trims;  // the optimised trims (SI), if any
  double vmg() const { return result.solution.speed * std::cos(twa); }
};

// The equilibrium of one polar point: the polar's balances, roll adjustments, heel and
// trims at that TWS and TWA.
EquilibriumSpec point_spec(const PolarSpec& spec, double tws, double twa);

// Progress callback: fraction done (0..1).
std::vector<PolarPoint> compute_polar(const PolarSpec& spec, host::PluginHost& host,
                                      const std::function<void(double)>& progress = {});

// CSV: tws_kn, twa_deg, mode, bsp_kn, vmg_kn, heel_deg, leeway_deg, pitch_deg,
// sinkage_m, rudder_deg, the roll adjustment and the optimised trims (SI), residual,
// converged, within_ranges, iterations (one row per point).
void write_polar_csv(const std::vector<PolarPoint>& points, const std::filesystem::path& file);
// The polar plot as SVG and PNG (drawn once with Cairo): one curve per TWS (sailable
// points), the best upwind and downwind VMG angles marked, foiling points dotted, and
// any point that did not converge or is not sailable drawn as a red cross.
void write_polar_plots(const std::vector<PolarPoint>& points, const std::string& title,
                       const std::filesystem::path& svg, const std::filesystem::path& png);

}  // namespace pasim::vpp
