// The Moth's polar against published Moth performance (the plausibility test),
// and the sail depowering once the crew is hiked out.
#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "host/plugin_host.hpp"
#include "pasim/units.hpp"
#include "pasim/vpp/equilibrium.hpp"
#include "pasim/vpp/polar.hpp"
#include "pasim/vpp/trim_optimiser.hpp"
#include "temp_files.hpp"

using namespace pasim;
using namespace pasim::vpp;

namespace {
const std::filesystem::path source_dir = PASIM_SOURCE_DIR;

// The set-up of docs/vpp.md: roll balanced by the crew's y and then the flat at 20 deg
// of windward heel (10-20, up to 25-30 deg upwind, MOTH_PUBLIC_DATA.md section 4), the
// sailor at x = -0.35 m, foiling branch from 0.9 m.
PolarSpec moth_polar(std::vector<double> tws_kn, std::vector<double> twa_deg) {
  PolarSpec spec;
  spec.boat = source_dir / "boats/moth/moth.yaml";
  for (double v : tws_kn) spec.tws.push_back(v * units::knot);
  for (double a : twa_deg) spec.twa.push_back(a * units::deg);
  spec.balances = {true, true, true, true, true, true};
  spec.rudder = "rudder";
  spec.roll_adjustment = "crew_y";
  spec.depower_adjustment = "flat";
  spec.heel = 20.0 * units::deg;
  spec.trims = {{"flat", 1.0}, {"crew_x", -0.35}};
  spec.foiling_height = 0.9;
  return spec;
}

const PolarPoint& at(const std::vector<PolarPoint>& points, double tws_kn, double twa_deg) {
  const auto it = std::find_if(points.begin(), points.end(), [&](const PolarPoint& p) {
    return std::abs(p.tws - tws_kn * units::knot) < 1e-9 && std::abs(p.twa - twa_deg * units::deg) < 1e-9;
  });
  if (it == points.end()) throw std::logic_error("no such polar point");
  return *it;
}
}  // namespace

TEST(Equilibrium, TheSailDepowersOnceTheCrewIsHikedOut) {
  // TWS 12 kn close-hauled (TWA 40) at 15 deg windward heel: at full power the crew
  // would need to sit beyond the end of the wing (1.45 m); hiked to the end, the flat
  // balances roll instead, below full power, and every balance holds.
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  EquilibriumSpec spec;
  spec.tws = 12.0 * units::knot;
  spec.twa = 40.0 * units::deg;
  spec.balances = {true, true, true, true, true, true};
  spec.rudder = "rudder";
  spec.roll_adjustment = "crew_y";
  spec.heel = 15.0 * units::deg;
  spec.trims = {{"flat", 1.0}, {"crew_x", -0.35}};
  EquilibriumGuess start;
  start.speed = 3.0;
  start.roll_trim = 1.25;
  Equilibrium crew_only(source_dir / "boats/moth/moth.yaml", plugins, spec);
  const EquilibriumResult overpowered = crew_only.solve(start);
  ASSERT_TRUE(overpowered.converged) << overpowered.solver.message;
  EXPECT_GT(overpowered.solution.roll_trim, 1.45);
  EXPECT_FALSE(overpowered.within_ranges);

  spec.depower_adjustment = "flat";
  Equilibrium moth(source_dir / "boats/moth/moth.yaml", plugins, spec);
  const EquilibriumResult r = moth.solve(start);
  ASSERT_TRUE(r.converged) << r.solver.message;
  EXPECT_TRUE(r.depowered);
  EXPECT_TRUE(r.within_ranges);
  EXPECT_DOUBLE_EQ(r.solution.roll_trim, 1.45);
  EXPECT_GT(r.solution.depower_trim, 0.3);
  EXPECT_LT(r.solution.depower_trim, 0.99);
  EXPECT_NEAR(r.state.attitude[0], 15.0 * units::deg, 1e-12);
  for (double a : r.accelerations) EXPECT_NEAR(a, 0.0, 1e-5);

  // The same state with the crew and the flat both held there is an equilibrium too.
  EquilibriumSpec held = spec;
  held.balances = {true, true, true, false, true, true};
  held.roll_adjustment.clear();
  held.depower_adjustment.clear();
  held.trims = {{"flat", r.solution.depower_trim}, {"crew_x", -0.35}, {"crew_y", 1.45}};
  Equilibrium check(source_dir / "boats/moth/moth.yaml", plugins, held);
  EquilibriumGuess g = r.solution;
  g.heel = 15.0 * units::deg;
  const auto a = check.accelerations(g);
  for (double v : a) EXPECT_NEAR(v, 0.0, 1e-5);
}

TEST(Equilibrium, ADepowerNeedsTheCrewFirst) {
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  EquilibriumSpec spec;
  spec.balances = {true, true, true, true, true, true};
  spec.rudder = "rudder";
  spec.depower_adjustment = "flat";
  EXPECT_THROW(Equilibrium(source_dir / "boats/moth/moth.yaml", plugins, spec), ConfigError);
  spec.roll_adjustment = "crew_y";
  spec.depower_adjustment = "crew_y";
  EXPECT_THROW(Equilibrium(source_dir / "boats/moth/moth.yaml", plugins, spec), ConfigError);
}

TEST(MothPolar, ComparesWithPublishedMothPerformance) {
  // TWS 6-20 kn. The published figures (MOTH_PUBLIC_DATA.md section 4, from Beaver &
  // Zseleczky 2009 [BZ09], the Williams sailing data and the Eggert and Waldman VPPs
  // tabulated by Waldman [Wal, table 3.5], class records):
  // - take-off in 7-8 kn of wind: on the hull at 6 kn, foiling on a reach at 10 kn;
  // - upwind 10-14 kn of boat speed typical, 15 kn for top sailors (BZ09); Williams:
  //   12.6 kn upwind in 9.7 kn of wind;
  // - downwind in 9.7 kn of wind: 14.2 kn (Williams, measured), 17.3 kn (Eggert's
  //   VPP), 19.6 kn (Waldman's VPP);
  // - top speeds 25 kn (a 2008 GPS speed run at TWA 145 in 25 kn) to 31-36 kn (records).
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  const auto points = compute_polar(moth_polar({6, 10, 20}, {50, 90, 125, 145}), plugins);
  for (const auto& p : points) {
    EXPECT_TRUE(p.result.converged && p.result.within_ranges)
        << p.tws / units::knot << " kn, " << p.twa / units::deg << " deg: " << p.result.solver.message;
    if (p.mode == "foiling") {
      EXPECT_LT(std::abs(p.result.solution.leeway), 5.0 * units::deg);  // 2-5 deg sailing
      EXPECT_LT(std::abs(p.result.solution.pitch), 3.0 * units::deg);   // 0 +- 1 deg foiling
    }
  }
  for (double twa : {50.0, 90.0, 125.0, 145.0}) {
    EXPECT_EQ(at(points, 6, twa).mode, "displacement") << twa;
  }
  EXPECT_EQ(at(points, 10, 90).mode, "foiling");
  EXPECT_EQ(at(points, 10, 125).mode, "foiling");
  const double upwind = at(points, 10, 50).result.solution.speed / units::knot;
  EXPECT_EQ(at(points, 10, 50).mode, "foiling");
  EXPECT_GT(upwind, 0.75 * 12.6);  // Williams' 12.6 kn, the model within 25 %
  EXPECT_LT(upwind, 15.0);         // not beyond the top sailors' (BZ09)
  const double downwind = at(points, 10, 125).result.solution.speed / units::knot;
  EXPECT_GT(downwind, 14.2);        // at least the sailed figure...
  EXPECT_LT(downwind, 1.1 * 19.6);  // ...and within the VPPs' spread
  double fastest = 0.0;
  for (const auto& p : points)
    if (p.tws == 20.0 * units::knot) fastest = std::max(fastest, p.result.solution.speed / units::knot);
  EXPECT_GT(fastest, 20.0);
  EXPECT_LT(fastest, 36.0);
  // BZ09: once foiling, the boat speed rarely drops below the wind speed. The model
  // holds it on a reach and downwind; upwind in 20 kn it is slower (docs/vpp.md).
  for (const auto& p : points) {
    if (p.mode == "foiling" && p.twa >= 90.0 * units::deg) {
      EXPECT_GT(p.result.solution.speed, 0.8 * p.tws) << p.tws / units::knot << " kn, " << p.twa / units::deg << " deg";
    }
  }
}

TEST(TrimOptimiser, ChoosesTheWindwardHeelWithinItsLimit) {
  // The held heel as a trim (a Moth sailor heels to windward, 10-30 deg): on a reach in
  // 16 kn with the crew hiked out and the sail depowered, more windward heel carries
  // more sail (the crew's lever and the sail's lift both tilt), so the best heel is at
  // or near the limit and is faster than the 10 deg start.
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  const PolarSpec p = moth_polar({16}, {90});
  EquilibriumSpec spec = point_spec(p, 16.0 * units::knot, 90.0 * units::deg);
  spec.heel = 10.0 * units::deg;
  spec.max_heel = 25.0 * units::deg;
  Equilibrium moth(p.boat, plugins, spec);
  const auto range = moth.trim_range(held_heel_trim);
  EXPECT_DOUBLE_EQ(range.second, 25.0 * units::deg);
  EquilibriumGuess start;
  start.speed = 9.0;
  start.sinkage = -0.9;
  start.roll_trim = 1.45;
  const EquilibriumResult at_ten = moth.solve(start);
  ASSERT_TRUE(at_ten.converged && at_ten.within_ranges) << at_ten.solver.message;
  const TrimResult best = optimise_trims(moth, {held_heel_trim}, at_ten.solution, TrimObjective::speed);
  ASSERT_TRUE(best.converged);
  EXPECT_GT(best.trims[0].second, 15.0 * units::deg);
  EXPECT_LE(best.trims[0].second, 25.0 * units::deg + 1e-9);
  EXPECT_NEAR(best.equilibrium.state.attitude[0], best.trims[0].second, 1e-12);
  EXPECT_GT(best.equilibrium.solution.speed, at_ten.solution.speed);

  // Without a roll adjustment the heel is not held: no such trim.
  EquilibriumSpec free = spec;
  free.roll_adjustment.clear();
  free.depower_adjustment.clear();
  Equilibrium unheld(p.boat, plugins, free);
  EXPECT_THROW(unheld.trim_range(held_heel_trim), ConfigError);
}

TEST(MothPolar, UnreachablePointsAreReportedNotHidden) {
  // Head to wind (TWA 0) no sail drives the Moth; the test box with no thrust has only
  // the trivial state at rest, outside the sailing envelope. Both are in the polar,
  // flagged as not converged with the reason.
  host::PluginHost plugins({PASIM_BUILD_PLUGIN_DIR});
  const auto moth = compute_polar(moth_polar({10}, {0, 90}), plugins);
  ASSERT_EQ(moth.size(), 2u);
  EXPECT_FALSE(moth[0].result.converged);
  EXPECT_FALSE(moth[0].result.solver.message.empty());
  EXPECT_TRUE(moth[1].result.converged && moth[1].result.within_ranges);
  PolarSpec box;
  box.boat = source_dir / "boats/test_box/test_box.yaml";
  box.tws = {0.0};
  box.twa = {0.0};
  box.balances = {true, false, true, false, true, false};
  box.trims = {{"throttle", 0.0}};
  const auto still = compute_polar(box, plugins);
  ASSERT_EQ(still.size(), 1u);
  EXPECT_FALSE(still[0].result.converged);
  EXPECT_NE(still[0].result.solver.message.find("left the sailing envelope"), std::string::npos)
      << still[0].result.solver.message;
  test::TempDir dir;
  write_polar_csv(still, dir.path() / "box.csv");
  std::ifstream csv(dir.path() / "box.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_NE(row.find(",0,1,"), std::string::npos) << row;  // converged 0, within_ranges 1
}
