// A uniform true wind whose speed and direction follow a time table, linear between
// its points and held after the last (thesis 3.7.3: the take-off run's wind rising
// from 6.7 to 10 kn over 6 s).
#pragma once

#include <vector>

#include "pasim/plugin.hpp"
#include "pasim/wind_override.hpp"

namespace pasim::plugins {

class WindSchedule final : public Environment {
 public:
  static ParameterSchema schema();
  explicit WindSchedule(const Parameters& parameters);
  void sample(const Vec3& point_ned, double time, EnvironmentSample& sample) const override;
  // True wind speed (m/s) and direction (rad, from, clockwise from north) at `time`.
  double tws(double time) const { return at(tws_, time); }
  double twd(double time) const { return at(twd_, time); }
  // tws, twd, release (pasim/wind_override.hpp): held over the schedule until released.
  bool command(std::string_view name, std::span<const double> values) override { return override_.command(name, values); }

 private:
  double at(const std::vector<double>& values, double time) const;
  std::vector<double> times_, tws_, twd_;
  bool steady_direction_ = false;  // one direction: its unit vector is kept
  Vec3 upwind_ = Vec3::Zero();   // (cos twd, sin twd, 0): towards where the wind comes from
  WindOverride override_;
};

}  // namespace pasim::plugins
