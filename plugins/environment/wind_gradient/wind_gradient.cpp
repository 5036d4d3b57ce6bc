#include "wind_gradient.hpp"

#include <algorithm>
#include <cmath>

namespace pasim::plugins {

ParameterSchema WindGradient::schema() {
  ParameterSchema s;
  s.choice("profile", {"logarithmic", "power"},
           "logarithmic: U(h) = U_ref ln(h / z0) / ln(h_ref / z0); power: U(h) = U_ref (h / h_ref)^alpha")
      .with_default(std::string("logarithmic"));
  s.real("reference_height", "m", "height h_ref at which the wind in the sample is the true wind (10 m: "
                                  "meteorological and ORC convention)")
      .with_default(10.0)
      .above(0.0);
  s.real("roughness", "m", "logarithmic: roughness length z0 (open sea 0.0002 m, Wieringa 1992)")
      .with_default(2e-4)
      .above(0.0);
  s.real("exponent", "1", "power: exponent alpha (0.11 at sea in near-neutral air, Hsu et al. 1994)")
      .with_default(0.11)
      .in_range(0.0, 1.0);
  s.real("twist", "rad/m", "change of direction per metre of height above h_ref (positive veers: twd grows with "
                           "height)")
      .with_default(0.0)
      .in_range(-0.2, 0.2);
  s.real("minimum_height", "m", "below this height the profile's value there is held (the log law has no value "
                                "at or below z0)")
      .with_default(0.1)
      .above(0.0);
  return s;
}

WindGradient::WindGradient(const Parameters& p)
    : logarithmic_(p.text("profile") == "logarithmic"),
      reference_height_(p.real("reference_height")),
      roughness_(p.real("roughness")),
      exponent_(p.real("exponent")),
      twist_(p.real("twist")),
      minimum_height_(p.real("minimum_height")) {
  if (logarithmic_ && p.given("exponent")) p.fail("exponent", "only used with profile: power");
  if (!logarithmic_ && p.given("roughness")) p.fail("roughness", "only used with profile: logarithmic");
  if (logarithmic_) {
    if (!(minimum_height_ > roughness_))
      p.fail("minimum_height", "must be above the roughness length z0 (" + std::to_string(roughness_) + " m)");
    if (!(reference_height_ > roughness_))
      p.fail("reference_height", "must be above the roughness length z0 (" + std::to_string(roughness_) + " m)");
    log_reference_ = std::log(reference_height_ / roughness_);
  }
  if (minimum_height_ > reference_height_) p.fail("minimum_height", "must not be above reference_height");
}

double WindGradient::speed_factor(double height) const {
  const double h = std::max(height, minimum_height_);
  // Logarithmic law of the neutral surface layer, U(h) = u* / kappa ln(h / z0) (Stull
  // 1988, eq. 9.7.5c), as a ratio to U(h_ref) so the friction velocity cancels; power law
  // U(h) / U_ref = (h / h_ref)^alpha (Hsu, Meindl & Gilhousen 1994, eq. 1).
  return logarithmic_ ? std::log(h / roughness_) / log_reference_ : std::pow(h / reference_height_, exponent_);
}

double WindGradient::twist_angle(double height) const {
  return twist_ * (std::max(height, minimum_height_) - reference_height_);
}

void WindGradient::sample(const Vec3& p, double, EnvironmentSample& s) const {
  const double height = -p.z();  // above the mean surface (docs/conventions.md)
  const double k = speed_factor(height);
  const double wn = k * s.wind_ned.x(), we = k * s.wind_ned.y();
  if (twist_ == 0.0) {
    s.wind_ned.x() = wn;
    s.wind_ned.y() = we;
    return;
  }
  // A veer of delta turns the air velocity by +delta about the down axis (as gusts).
  const double a = twist_angle(height), c = std::cos(a), sn = std::sin(a);
  s.wind_ned.x() = wn * c - we * sn;
  s.wind_ned.y() = wn * sn + we * c;
}

}  // namespace pasim::plugins

PASIM_PLUGIN(pasim::plugins::WindGradient, "1.0",
             "Wind gradient over the water: logarithmic or power-law profile from 10 m, with twist, on the wind in the "
             "sample")
