#include "scripted.hpp"

#include <algorithm>
#include <array>
#include <set>

#include "pasim/breakpoints.hpp"
#include "pasim/physics/csv_table.hpp"

namespace pasim::plugins {

namespace {
ParameterSchema schedule_schema() {
  ParameterSchema s;
  s.text("adjustment", "the boat adjustment this schedule drives (each at most once)");
  s.text("unit", "unit of the values: deg, m, 1, %... (its dimension must be the adjustment's)")
      .with_default(std::string("1"));
  s.vector("times", "s", "times of the points, increasing").at_least(0.0);
  s.vector("values", "1", "the adjustment's demand at each time, as numbers in `unit`");
  s.choice("interpolation", {"linear", "step"}, "linear between points, or each value held until the next time")
      .with_default(std::string("linear"));
  return s;
}
}  // namespace

ParameterSchema Scripted::schema() {
  ParameterSchema s;
  s.records("schedules", schedule_schema(), "one time table per adjustment").with_default(ParameterRecords{});
  s.path("file", "CSV of time tables: a time column (time_s) and one column per adjustment, named by it with "
                 "its unit (crew_x_m, rudder_deg, flat); empty: none")
      .with_default(std::string());
  s.choice("file_interpolation", {"linear", "step"}, "interpolation of the file's columns").with_default(std::string("linear"));
  return s;
}

Scripted::Scripted(const Parameters& p) {
  std::set<std::string> seen;
  if (p.given("file")) {
    // Columns of the file: the time axis, then one schedule per column (csv_table.hpp:
    // units from the header's suffix, errors at the file's line and column).
    const std::filesystem::path file = p.path("file");
    physics::CsvTableOptions options;
    options.inputs = {"time"};
    options.dimensions.emplace("time", units::Dimension::time());
    const physics::CsvTable table = physics::read_csv_table(file, options);
    const auto& times = table.grid.axis(0).points();
    for (std::size_t k = 0; k < table.outputs.size(); ++k) {
      const physics::CsvColumn& c = table.outputs[k];
      Schedule s;
      s.adjustment = c.name;
      s.unit = c.unit.empty() ? "1" : c.unit;
      s.dimension = c.dimension;
      s.checked_dimension = c.unit.empty() ? std::nullopt : std::optional<units::Dimension>(c.dimension);
      SourceLocation at = SourceLocation::in_file(file.string());
      at.line = 1;
      at.column = c.column;
      s.adjustment_where = s.unit_where = at;
      if (!seen.insert(s.adjustment).second) throw ConfigError(at, "'" + s.adjustment + "' is scheduled twice");
      s.times = times;
      for (std::size_t i = 0; i < times.size(); ++i) {
        const std::array<std::size_t, 1> index{i};
        s.values.push_back(table.grid.node(index, k));
      }
      s.steps = p.text("file_interpolation") == "step";
      schedules_.push_back(std::move(s));
    }
  }
  if (p.records("schedules").empty() && schedules_.empty())
    p.fail("schedules", "give schedules, or a file of time tables");
  for (const Parameters& e : p.records("schedules")) {
    Schedule s;
    s.adjustment = e.text("adjustment");
    s.adjustment_where = e.where("adjustment");
    if (!seen.insert(s.adjustment).second) e.fail("adjustment", "'" + s.adjustment + "' is scheduled twice");
    s.unit = e.text("unit");
    s.unit_where = e.where("unit");
    units::Unit u;
    try {
      u = units::parse_unit(s.unit == "1" ? "" : s.unit);
    } catch (const std::exception& x) {
      e.fail("unit", x.what());
    }
    s.dimension = u.dimension;
    s.checked_dimension = u.dimension;
    s.times = e.vector("times");
    for (double v : e.vector("values")) s.values.push_back(v * u.scale);
    if (s.times.empty()) e.fail("times", "give at least one point");
    if (s.values.size() != s.times.size())
      e.fail("values", "needs one value per time (" + std::to_string(s.times.size()) + "), found " +
                           std::to_string(s.values.size()));
    for (std::size_t i = 1; i < s.times.size(); ++i)
      if (!(s.times[i] > s.times[i - 1])) e.fail("times", "times must increase strictly");
    s.steps = e.text("interpolation") == "step";
    schedules_.push_back(std::move(s));
  }
}

std::vector<std::string> Scripted::owned_adjustments() const {
  std::vector<std::string> names;
  for (const auto& s : schedules_) names.push_back(s.adjustment);
  return names;
}

void Scripted::bind(const BindingContext& context) {
  for (const auto& s : schedules_) {
    const std::size_t i = context.adjustment(s.adjustment, s.adjustment_where);
    const auto dimension = context.adjustment_dimension(i);
    // A file column without a unit suffix is SI in the adjustment's own dimension.
    if (dimension && s.checked_dimension && !(*dimension == s.dimension)) {
      throw ConfigError(s.unit_where, "unit '" + s.unit + "' is in " + units::si_symbol(s.dimension) +
                                          " but adjustment '" + s.adjustment + "' is in " + units::si_symbol(*dimension));
    }
  }
}

double Scripted::value(std::size_t k, double time) const {
  const Schedule& s = schedules_[k];
  // A step table holds each value until the next time: the lower breakpoint's value.
  return s.steps ? s.values[bracket(s.times, time).lower] : held_linear(s.times, s.values, time);
}

void Scripted::control(const ControlInput& in, std::span<double> demands) {
  for (std::size_t k = 0; k < schedules_.size() && k < demands.size(); ++k) demands[k] = value(k, in.time);
}

}  // namespace pasim::plugins

PASIM_PLUGIN(pasim::plugins::Scripted, "1.0", "Adjustments following time tables (linear or steps), from YAML")
