#include "pasim/vpp/polar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include <cairo/cairo-svg.h>
#include <cairo/cairo.h>
#include <fmt/format.h>

#include "pasim/units.hpp"
#include "pasim/vpp/trim_optimiser.hpp"

namespace pasim::vpp {

namespace {
// A displacement start: a third of the wind speed, floating; a foiling start: the
// foiling height and faster than the wind (a foiler's force balance also has a slow
// solution, pitched up near the drag hump, which is not the boat's).
EquilibriumGuess start(bool foiling, double tws, double height) {
  EquilibriumGuess g;
  g.speed = foiling ? std::max(1.6 * tws, 6.0) : std::max(0.35 * tws, 0.5);
  g.sinkage = foiling ? -height : 0.0;
  return g;
}


int rank(const PolarPoint& p) { return (p.result.converged ? 2 : 0) + (p.result.within_ranges ? 1 : 0); }

// One branch's solution at one point from `guess`: the equilibrium, the optimised trims
// (thesis figure 3.9), and the mode it ended in.
PolarPoint solve_point(Equilibrium& equilibrium, const PolarSpec& spec, const std::string& mode,
                       const EquilibriumGuess& guess) {
  const EquilibriumSpec& e = equilibrium.spec();
  for (const auto& [name, value] : spec.trims) equilibrium.set_trim(name, value);
  PolarPoint p{e.tws, e.twa, mode, equilibrium.solve(guess), {}};
  if (!spec.optimise.empty() && p.result.converged) {
    const TrimResult t = optimise_trims(equilibrium, spec.optimise, p.result.solution,
                                        spec.maximise_vmg ? TrimObjective::vmg : TrimObjective::speed);
    if (t.converged) {
      p.result = t.equilibrium;
      p.trims = t.trims;
    }
  }
  // The mode is where the branch ended: a foiling start that fell back onto the hull
  // is a displacement solution, a hull start that trims lifted out is foiling.
  if (spec.foiling_height > 0.0 && p.result.converged)
    p.mode = p.result.solution.sinkage < -0.5 * spec.foiling_height ? "foiling" : "displacement";
  if (!spec.roll_adjustment.empty()) p.trims.emplace_back(spec.roll_adjustment, p.result.solution.roll_trim);
  if (!spec.depower_adjustment.empty())
    p.trims.emplace_back(spec.depower_adjustment, std::isnan(p.result.solution.depower_trim)
                                                      ? equilibrium.trim(spec.depower_adjustment)
                                                      : p.result.solution.depower_trim);
  return p;
}

// A branch's solution at TWS `from` carried to TWS `to` at the same TWA in steps of at
// most 2 kn (natural-parameter continuation in the wind speed; Allgower & Georg,
// "Introduction to numerical continuation methods", SIAM 2003, ch. 1): the solution at
// the last step before `to`, as a start there, or nothing if a step is lost.
std::optional<EquilibriumGuess> continue_in_tws(const PolarSpec& spec, host::PluginHost& host, double twa,
                                                const std::string& mode, double from, EquilibriumGuess guess,
                                                double to) {
  constexpr double max_step = 2.0 * units::knot;
  const int steps = static_cast<int>(std::ceil(std::abs(to - from) / max_step));
  for (int k = 1; k < steps; ++k) {
    const double tws = from + (to - from) * k / steps;
    Equilibrium equilibrium(spec.boat, host, point_spec(spec, tws, twa));
    const PolarPoint p = solve_point(equilibrium, spec, mode, guess);
    if (rank(p) != 3 || p.mode != mode) return std::nullopt;
    guess = p.result.solution;
  }
  return guess;
}
}  // namespace

EquilibriumSpec point_spec(const PolarSpec& spec, double tws, double twa) {
  EquilibriumSpec e;
  e.tws = tws;
  e.twa = twa;
  e.balances = spec.balances;
  e.rudder = spec.rudder;
  e.roll_adjustment = spec.roll_adjustment;
  e.depower_adjustment = spec.depower_adjustment;
  e.heel = spec.heel;
  e.max_heel = spec.max_heel;
  e.trims = spec.trims;
  return e;
}

std::vector<PolarPoint> compute_polar(const PolarSpec& spec, host::PluginHost& host,
                                      const std::function<void(double)>& progress) {
  std::vector<PolarPoint> points;
  const std::size_t total = spec.tws.size() * spec.twa.size();
  std::size_t done = 0;
  // Warm starts per branch: the last point of this TWS (along the TWA sweep) and the
  // same TWA at an earlier TWS (continuation in wind speed, which a cold start at a
  // high TWS needs: the crew hiked out and the sail depowered are far from any start).
  struct Earlier {
    double tws = 0.0;
    EquilibriumGuess solution;
  };
  std::map<std::string, std::vector<std::optional<Earlier>>> earlier;
  for (double tws : spec.tws) {
    std::map<std::string, EquilibriumGuess> warm;  // per branch, along the TWA sweep
    std::set<std::string> lighter_tried;
    for (std::size_t a = 0; a < spec.twa.size(); ++a) {
      const double twa = spec.twa[a];
      Equilibrium equilibrium(spec.boat, host, point_spec(spec, tws, twa));
      std::vector<PolarPoint> candidates;
      for (const bool foiling : {false, true}) {
        if (foiling && !(spec.foiling_height > 0.0)) continue;
        const std::string mode = foiling ? "foiling" : "displacement";
        auto& column = earlier[mode];
        column.resize(spec.twa.size());
        std::vector<EquilibriumGuess> starts;
        if (warm.count(mode)) starts.push_back(warm[mode]);
        if (column[a]) starts.push_back(column[a]->solution);
        EquilibriumGuess cold = start(foiling, tws, spec.foiling_height);
        // A cold start puts the crew where the boat file (or --trim) has it, and then
        // hiked most of the way out to either side (which side holds the boat up is the
        // boat's: the roll adjustment's sign is not known here), when the branch has no
        // warm start.
        if (!spec.roll_adjustment.empty()) cold.roll_trim = equilibrium.trim(spec.roll_adjustment);
        starts.push_back(cold);
        if (!spec.roll_adjustment.empty() && starts.size() == 1) {
          const auto [low, high] = equilibrium.trim_range(spec.roll_adjustment);
          for (const double end : {high, low}) {
            cold.roll_trim = end - 0.15 * (end - 0.5 * (low + high));
            starts.push_back(cold);
          }
        }
        std::optional<PolarPoint> best_here;
        const auto consider = [&](const EquilibriumGuess& guess) {
          PolarPoint p = solve_point(equilibrium, spec, mode, guess);
          const bool better = !best_here || rank(p) > rank(*best_here) ||
                              (rank(p) == rank(*best_here) && p.result.solution.speed > best_here->result.solution.speed);
          if (better) best_here = p;
          // One displacement solution is enough; the first sailable foiling one is the
          // branch's (warm starts follow the branch, the cold start is faster than the wind).
          return foiling ? p.mode == mode && rank(p) == 3 : p.result.converged;
        };
        bool found = false;
        for (const auto& guess : starts)
          if ((found = consider(guess))) break;
        // No start along this sweep and lost from the others: carried from the earlier
        // TWS in small steps (where the sweep has a solution, a branch lost along it has
        // ended, as the foiling one does upwind).
        if (!found && !warm.count(mode) && column[a] && std::abs(tws - column[a]->tws) > 2.0 * units::knot + 1e-9) {
          if (const auto carried = continue_in_tws(spec, host, twa, mode, column[a]->tws, column[a]->solution, tws))
            found = consider(*carried);
        }
        // No earlier solution at all (the first wind speed): from a cold start in two
        // thirds of the wind, where the sail's moments are half as large, carried up;
        // once per sweep and branch (a branch that does not exist costs one try).
        if (!found && !warm.count(mode) && !column[a] && !lighter_tried.count(mode)) {
          lighter_tried.insert(mode);
          const double lighter = 2.0 / 3.0 * tws;
          Equilibrium light(spec.boat, host, point_spec(spec, lighter, twa));
          EquilibriumGuess g = start(foiling, lighter, spec.foiling_height);
          if (!spec.roll_adjustment.empty()) g.roll_trim = light.trim(spec.roll_adjustment);
          const PolarPoint p = solve_point(light, spec, mode, g);
          if (rank(p) == 3 && p.mode == mode) {
            if (const auto carried = continue_in_tws(spec, host, twa, mode, lighter, p.result.solution, tws))
              consider(*carried);
          }
        }
        if (best_here->result.converged && best_here->mode == mode) {
          warm[mode] = best_here->result.solution;
          column[a] = Earlier{tws, best_here->result.solution};
        }
        candidates.push_back(*best_here);
      }
      // The faster converged branch is the boat's; if none converged, report the first.
      const auto best = std::max_element(candidates.begin(), candidates.end(), [](const auto& p, const auto& q) {
        if (rank(p) != rank(q)) return rank(p) < rank(q);
        return p.result.solution.speed < q.result.solution.speed;
      });
      points.push_back(*best);
      if (progress) progress(static_cast<double>(++done) / static_cast<double>(total));
    }
  }
  return points;
}

void write_polar_csv(const std::vector<PolarPoint>& points, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  std::vector<std::string> trim_names;
  for (const auto& p : points)
    for (const auto& t : p.trims)
      if (std::find(trim_names.begin(), trim_names.end(), t.first) == trim_names.end()) trim_names.push_back(t.first);
  out << "tws_kn,twa_deg,mode,bsp_kn,vmg_kn,heel_deg,leeway_deg,pitch_deg,sinkage_m,rudder_deg,";
  for (const auto& n : trim_names) out << "trim/" << n << ",";
  out << "residual,converged,within_ranges,iterations\n";
  for (const auto& p : points) {
    const auto& s = p.result.solution;
    out << fmt::format("{:.3f},{:.2f},{},{:.4f},{:.4f},{:.3f},{:.3f},{:.3f},{:.4f},{:.3f},", p.tws / units::knot,
                       p.twa / units::deg, p.mode, s.speed / units::knot, p.vmg() / units::knot, s.heel / units::deg,
                       s.leeway / units::deg, s.pitch / units::deg, s.sinkage, s.rudder / units::deg);
    for (const auto& n : trim_names) {
      const auto it = std::find_if(p.trims.begin(), p.trims.end(), [&](const auto& t) { return t.first == n; });
      out << (it != p.trims.end() ? fmt::format("{:.5g}", it->second) : std::string()) << ",";
    }
    out << fmt::format("{:.3e},{},{},{}\n", p.result.solver.residual_norm, p.result.converged ? 1 : 0,
                       p.result.within_ranges ? 1 : 0, p.result.solver.iterations);
  }
}

namespace {
// The polar drawn on a Cairo context of `size` x `size` points: speed rings every 5
// kn, spokes every 30 deg, one curve per TWS, the best upwind and downwind VMG
// squares, foiling points as dots, unsailable points as red crosses.
void draw_polar(cairo_t* cr, const std::vector<PolarPoint>& points, const std::string& title, double size) {
  double vmax = 1.0;
  for (const auto& p : points)
    if (p.result.converged) vmax = std::max(vmax, p.result.solution.speed / units::knot);
  vmax = std::ceil(vmax / 5.0) * 5.0;
  const double cx = 0.19 * size, cy = 0.5 * size, radius = 0.44 * size;
  const auto xy = [&](double twa, double knots) {
    // Upwind at the top, the starboard half to the right (a half polar).
    return std::pair<double, double>{cx + radius * knots / vmax * std::sin(twa), cy - radius * knots / vmax * std::cos(twa)};
  };
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 12);
  const auto text = [&](double x, double y, const std::string& t, double r, double g, double b) {
    cairo_set_source_rgb(cr, r, g, b);
    cairo_move_to(cr, x, y);
    cairo_show_text(cr, t.c_str());
  };
  text(10, 20, title, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  for (double k = 5.0; k <= vmax + 1e-9; k += 5.0) {
    cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
    cairo_new_path(cr);
    cairo_arc(cr, cx, cy, radius * k / vmax, -units::pi / 2, units::pi / 2);
    cairo_stroke(cr);
    text(cx + 3, cy - radius * k / vmax - 3, fmt::format("{:g} kn", k), 0.5, 0.5, 0.5);
  }
  for (int a = 0; a <= 180; a += 30) {
    const auto [x, y] = xy(a * units::deg, vmax);
    cairo_set_source_rgb(cr, 0.87, 0.87, 0.87);
    cairo_move_to(cr, cx, cy);
    cairo_line_to(cr, x, y);
    cairo_stroke(cr);
    text(x + 4, y, fmt::format("{}\u00b0", a), 0.5, 0.5, 0.5);
  }
  std::map<double, std::vector<const PolarPoint*>> by_tws;
  for (const auto& p : points) by_tws[p.tws].push_back(&p);
  constexpr std::array<std::array<double, 3>, 8> colours{{{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05}, {0.17, 0.63, 0.17},
                                                          {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                                          {0.89, 0.47, 0.76}, {0.09, 0.75, 0.81}}};
  std::size_t c = 0;
  for (const auto& [tws, list] : by_tws) {
    const auto& rgb = colours[c % colours.size()];
    const PolarPoint *up = nullptr, *down = nullptr;
    bool started = false;
    cairo_new_path(cr);
    for (const PolarPoint* p : list) {
      if (!p->result.converged || !p->result.within_ranges) continue;
      const auto [x, y] = xy(p->twa, p->result.solution.speed / units::knot);
      started ? cairo_line_to(cr, x, y) : cairo_move_to(cr, x, y);
      started = true;
      if (!up || p->vmg() > up->vmg()) up = p;
      if (!down || p->vmg() < down->vmg()) down = p;
    }
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
    for (const PolarPoint* p : list) {
      const auto [x, y] = xy(p->twa, p->result.solution.speed / units::knot);
      if (!p->result.converged || !p->result.within_ranges) {
        cairo_set_source_rgb(cr, 0.9, 0, 0);
        cairo_move_to(cr, x - 4, y - 4);
        cairo_line_to(cr, x + 4, y + 4);
        cairo_move_to(cr, x - 4, y + 4);
        cairo_line_to(cr, x + 4, y - 4);
        cairo_stroke(cr);
      } else if (p->mode == "foiling") {
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_arc(cr, x, y, 2.5, 0, 2 * units::pi);
        cairo_fill(cr);
      }
    }
    for (const PolarPoint* best : {up, down}) {
      if (!best || (best == up && best->vmg() <= 0.0) || (best == down && best->vmg() >= 0.0)) continue;
      const auto [x, y] = xy(best->twa, best->result.solution.speed / units::knot);
      cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
      cairo_rectangle(cr, x - 5, y - 5, 10, 10);
      cairo_stroke(cr);
    }
    text(size - 110, 40 + 16 * static_cast<double>(c), fmt::format("TWS {:.0f} kn", tws / units::knot), rgb[0], rgb[1], rgb[2]);
    ++c;
  }
  text(10, size - 10, "squares: best VMG up and down; dots: foiling; red crosses: not converged or not sailable", 0.33,
       0.33, 0.33);
}
}  // namespace

void write_polar_plots(const std::vector<PolarPoint>& points, const std::string& title,
                       const std::filesystem::path& svg, const std::filesystem::path& png) {
  constexpr double size = 640.0;
  cairo_surface_t* vector = cairo_svg_surface_create(svg.c_str(), size, size);
  cairo_t* cr = cairo_create(vector);
  draw_polar(cr, points, title, size);
  cairo_destroy(cr);
  cairo_surface_finish(vector);
  const cairo_status_t svg_status = cairo_surface_status(vector);
  cairo_surface_destroy(vector);
  if (svg_status != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot write " + svg.string());
  cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(size), static_cast<int>(size));
  cr = cairo_create(image);
  draw_polar(cr, points, title, size);
  cairo_destroy(cr);
  const cairo_status_t png_status = cairo_surface_write_to_png(image, png.c_str());
  cairo_surface_destroy(image);
  if (png_status != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot write " + png.string());
}

}  // namespace pasim::vpp
