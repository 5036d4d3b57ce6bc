// The atmospheric surface layer over the water: the wind already in the sample, taken as
// the wind at the reference height (10 m), scaled to the query point's height by a
// logarithmic or power-law profile and turned by a twist (direction changing with
// height). A modifier: list it after the base wind. Formulas and sources: README.md.
#pragma once

#include "pasim/plugin.hpp"

namespace pasim::plugins {

class WindGradient final : public Environment {
 public:
  static ParameterSchema schema();
  explicit WindGradient(const Parameters& parameters);
  void sample(const Vec3& point_ned, double time, EnvironmentSample& sample) const override;

  // U(h) / U(reference height) at a height h (m) above the mean surface (held below
  // minimum_height), and the direction change (rad, positive veers) at h.
  double speed_factor(double height) const;
  double twist_angle(double height) const;

 private:
  bool logarithmic_ = true;
  double reference_height_, roughness_, exponent_, twist_, minimum_height_;
  double log_reference_ = 1.0;  // ln(h_ref / z0)
};

}  // namespace pasim::plugins
