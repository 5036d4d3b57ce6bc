#include "wind_field.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "pasim/physics/csv_table.hpp"

namespace pasim::plugins {

namespace {
// True when the first line that is neither blank nor a comment has a column `time`
// (any unit), as physics::read_csv_table reads headers.
bool header_has_time(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
      if (b == std::string::npos) continue;
      try {
        if (physics::split_column_name(cell.substr(b, e - b + 1)).first == "time") return true;
      } catch (const std::exception&) {  // a bad unit: the table reader reports it
      }
    }
    return false;
  }
  return false;
}
}  // namespace

ParameterSchema WindField::schema() {
  ParameterSchema s;
  s.path("file", "CSV file: columns time (optional), north, east, tws, twd, units in the names (time_s, north_m, "
                 "east_m, tws_kn, twd_deg); one row per grid point");
  s.choice("outside", {"hold", "stop"},
           "outside the file's area or time span: hold the edge values (counted), or stop the run (a NaN wind, "
           "which the host reports as a divergence)")
      .with_default(std::string("hold"));
  return s;
}

WindField::WindField(const Parameters& p) : stop_outside_(p.text("outside") == "stop") {
  const std::filesystem::path file = p.path("file");
  std::ifstream in(file);
  if (!in) p.fail("file", "cannot open the wind field '" + file.string() + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  has_time_ = header_has_time(text);

  using D = units::Dimension;
  physics::CsvTableOptions options;
  if (has_time_) options.inputs.push_back("time");
  options.inputs.insert(options.inputs.end(), {"north", "east"});
  options.outputs = {"tws", "twd"};
  options.dimensions = {{"time", D::time()},
                        {"north", D::length()},
                        {"east", D::length()},
                        {"tws", D::length() / D::time()},
                        {"twd", D::angle()}};
  const physics::CsvTable table = physics::parse_csv_table(text, file.string(), options);

  // Each node's wind as the air's velocity (north, east): interpolating the vector, not
  // speed and direction, keeps 359 deg and 1 deg close and a calm node well defined.
  const physics::GridInterpolator& g = table.grid;
  const std::size_t dims = g.dimensions();
  std::vector<std::size_t> size(dims), index(dims, 0);
  std::size_t total = 1;
  for (std::size_t d = 0; d < dims; ++d) total *= (size[d] = g.axis(d).size());
  std::vector<double> values(2 * total);
  for (std::size_t n = 0; n < total; ++n) {
    std::size_t rest = n;
    for (std::size_t d = dims; d-- > 0;) {
      index[d] = rest % size[d];
      rest /= size[d];
    }
    const double tws = g.node(index, 0), twd = g.node(index, 1);
    if (tws < 0.0) {
      std::string where;
      for (std::size_t d = 0; d < dims; ++d)
        where += (d ? ", " : "") + table.inputs[d].header + " = " +
                 std::to_string(g.axis(d).points()[index[d]] / table.inputs[d].scale);
      throw ConfigError(SourceLocation::in_file(file.string()),
                        "tws must be >= 0; it is " + std::to_string(tws) + " m/s at " + where);
    }
    // Wind from twd moves the air towards twd + 180 deg (constant_wind's convention).
    values[2 * n] = -tws * std::cos(twd);
    values[2 * n + 1] = -tws * std::sin(twd);
  }
  std::vector<physics::GridAxis> axes;
  for (std::size_t d = 0; d < dims; ++d) axes.push_back(g.axis(d));
  grid_.emplace(std::move(axes), std::move(values), 2, std::vector<std::string>{"wind_north", "wind_east"});
}

Vec3 WindField::wind(double north, double east, double time, bool* inside) const {
  std::array<double, 3> x{};
  std::size_t n = 0;
  if (has_time_) x[n++] = time;
  x[n++] = north;
  x[n++] = east;
  const std::span<const double> at(x.data(), n);
  if (inside) *inside = grid_->in_range(at);
  std::array<double, 2> w{};
  // Multilinear: bilinear in (north, east), linear in time; clamp holds each axis's edge.
  grid_->evaluate(at, w, physics::InterpolationMethod::linear, physics::OutOfRangePolicy::clamp);
  return {w[0], w[1], 0.0};
}

void WindField::sample(const Vec3& p, double time, EnvironmentSample& s) const {
  bool inside = true;
  const Vec3 w = wind(p.x(), p.y(), time, &inside);
  if (!inside) {
    outside_count_.fetch_add(1, std::memory_order_relaxed);
    if (stop_outside_) {
      s.wind_ned = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
  }
  s.wind_ned = w;
}

}  // namespace pasim::plugins

PASIM_PLUGIN(pasim::plugins::WindField, "1.0",
             "True wind from a CSV grid over north, east (and time): bilinear in space, linear in time")
