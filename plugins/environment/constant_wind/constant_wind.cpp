#include "constant_wind.hpp"

#include <cmath>

namespace pasim::plugins {

ParameterSchema ConstantWind::schema() {
  ParameterSchema s;
  s.real("tws", "m/s", "true wind speed").at_least(0.0);
  s.real("twd", "rad", "true wind direction: where the wind blows FROM, clockwise from north (meteorological)")
      .with_default(0.0)
      .in_range(-2.0 * units::pi, 2.0 * units::pi);
  return s;
}

ConstantWind::ConstantWind(const Parameters& p) {
  // Wind from direction twd moves the air toward twd + 180 deg.
  tws_ = p.real("tws");
  twd_ = p.real("twd");
  wind_ned_ = Vec3(-tws_ * std::cos(twd_), -tws_ * std::sin(twd_), 0.0);
}

void ConstantWind::sample(const Vec3&, double, EnvironmentSample& s) const {
  s.wind_ned = override_.active() ? override_.wind_ned(tws_, twd_) : wind_ned_;
}

}  // namespace pasim::plugins

PASIM_PLUGIN(pasim::plugins::ConstantWind, "1.0", "Steady uniform true wind (speed and meteorological direction)")
