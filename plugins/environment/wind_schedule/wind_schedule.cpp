#include "wind_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "pasim/breakpoints.hpp"

namespace pasim::plugins {

ParameterSchema WindSchedule::schema() {
  ParameterSchema s;
  s.vector("times", "s", "times of the table's points, increasing; before the first and after the last the end "
                         "value is held")
      .at_least(0.0);
  s.vector("tws", "m/s", "true wind speed at each time").at_least(0.0);
  s.vector("twd", "rad", "true wind direction at each time (from, clockwise from north); one value: constant")
      .with_default(std::vector<double>{0.0})
      .in_range(-2.0 * units::pi, 2.0 * units::pi);
  return s;
}

WindSchedule::WindSchedule(const Parameters& p) : times_(p.vector("times")), tws_(p.vector("tws")), twd_(p.vector("twd")) {
  if (times_.empty()) p.fail("times", "give at least one time");
  for (std::size_t i = 1; i < times_.size(); ++i)
    if (!(times_[i] > times_[i - 1])) p.fail("times", "times must increase strictly");
  if (tws_.size() != times_.size())
    p.fail("tws", "needs one speed per time (" + std::to_string(times_.size()) + "), found " + std::to_string(tws_.size()));
  if (twd_.size() == 1) twd_.assign(times_.size(), twd_.front());
  if (twd_.size() != times_.size())
    p.fail("twd", "needs one direction per time (" + std::to_string(times_.size()) + ") or a single value");
  steady_direction_ = std::all_of(twd_.begin(), twd_.end(), [&](double d) { return d == twd_.front(); });
  upwind_ = Vec3(std::cos(twd_.front()), std::sin(twd_.front()), 0.0);
}

double WindSchedule::at(const std::vector<double>& v, double time) const { return held_linear(times_, v, time); }

void WindSchedule::sample(const Vec3&, double time, EnvironmentSample& s) const {
  // Wind from direction twd moves the air toward twd + 180 deg (as constant_wind).
  if (override_.active()) {
    s.wind_ned = override_.wind_ned(tws(time), twd(time));
    return;
  }
  const double speed = tws(time);
  if (steady_direction_) {
    s.wind_ned = -speed * upwind_;
    return;
  }
  const double from = twd(time);
  s.wind_ned = Vec3(-speed * std::cos(from), -speed * std::sin(from), 0.0);
}

}  // namespace pasim::plugins

PASIM_PLUGIN(pasim::plugins::WindSchedule, "1.0", "Uniform true wind following a time table of speed and direction")
