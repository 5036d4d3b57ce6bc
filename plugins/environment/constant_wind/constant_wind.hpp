// A steady, uniform true wind.
#pragma once

#include "pasim/plugin.hpp"
#include "pasim/wind_override.hpp"

namespace pasim::plugins {

class ConstantWind final : public Environment {
 public:
  static ParameterSchema schema();
  explicit ConstantWind(const Parameters& parameters);
  void sample(const Vec3& point_ned, double time, EnvironmentSample& sample) const override;
  // tws, twd, release (pasim/wind_override.hpp).
  bool command(std::string_view name, std::span<const double> values) override { return override_.command(name, values); }

 private:
  Vec3 wind_ned_;
  double tws_ = 0.0, twd_ = 0.0;
  WindOverride override_;
};

}  // namespace pasim::plugins
