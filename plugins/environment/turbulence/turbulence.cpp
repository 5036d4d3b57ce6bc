#include "turbulence.hpp"

#include <cmath>
#include <limits>

namespace pasim::plugins {

ParameterSchema Turbulence::schema() {
  ParameterSchema s;
  s.integer("seed", "seed of the random sequence (the same seed gives the same wind)").with_default(1LL).at_least(0);
  s.vector("intensity", "1",
           "turbulence intensities sigma / U of the longitudinal, lateral and vertical components, relative to the "
           "local wind speed U already in the sample (IEC 61400-1 ratios 1 : 0.8 : 0.5)")
      .with_length(3)
      .with_default(std::vector<double>{0.10, 0.08, 0.05})
      .in_range(0.0, 2.0);
  s.vector("sigma", "m/s", "standard deviations of the components in m/s, instead of intensity (then turbulence "
                           "also blows in a calm, along north and east)")
      .with_length(3)
      .with_default(std::vector<double>{0.0, 0.0, 0.0})
      .in_range(0.0, 50.0);
  s.vector("time_scale", "s", "integral time scales T = L / U of the components: the autocorrelation is "
                              "exp(-lag / T)")
      .with_length(3)
      .with_default(std::vector<double>{10.0, 4.0, 1.0})
      .above(0.0);
  s.real("grid_step", "s", "time between the process's nodes (linear between them); well below the smallest "
                           "time_scale")
      .with_default(0.05)
      .in_range(1e-4, 10.0);
  return s;
}

Turbulence::Turbulence(const Parameters& p) : step_(p.real("grid_step")) {
  if (p.given("sigma") && p.given("intensity")) p.fail("sigma", "give intensity or sigma, not both");
  relative_ = !p.given("sigma");
  const std::vector<double>& scale = p.vector(relative_ ? "intensity" : "sigma");
  const std::vector<double>& t = p.vector("time_scale");
  for (std::size_t k = 0; k < 3; ++k) {
    scale_[k] = scale[k];
    time_scale_[k] = t[k];
    if (step_ > 0.5 * t[k])
      p.fail("grid_step", "must be at most half the smallest time_scale (" + std::to_string(t[k]) +
                              " s), or the process is not resolved");
    // Gillespie (1996, Phys. Rev. E 54(2) 2084, eq. 1.3 and 2.6) for dx = -x/T dt + c dW:
    // x(t + h) = x(t) mu + sigma_x sqrt(1 - mu^2) n, mu = exp(-h / T), exact for any h.
    rho_[k] = std::exp(-step_ / t[k]);
    innovation_[k] = std::sqrt(1.0 - rho_[k] * rho_[k]);
  }
  engine_.seed(static_cast<std::uint64_t>(p.integer("seed")));
  // The first node from the stationary distribution: statistics hold from t = 0.
  nodes_.push_back({normal(), normal(), normal()});
}

double Turbulence::normal() const {
  // Box & Muller (1958, Ann. Math. Stat. 29, 610), written out so the sequence is the same
  // with every standard library (std::normal_distribution's algorithm is unspecified; the
  // mt19937_64 engine's output is fixed by the standard).
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  constexpr double scale = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * scale;  // (0, 1]
  const double u2 = static_cast<double>(engine_() >> 11) * scale;          // [0, 1)
  const double r = std::sqrt(-2.0 * std::log(u1)), a = 2.0 * units::pi * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

void Turbulence::generate_through(long long index) const {
  while (first_ + static_cast<long long>(nodes_.size()) <= index) {
    const Node& last = nodes_.back();
    Node next;
    for (std::size_t k = 0; k < 3; ++k) next[k] = rho_[k] * last[k] + innovation_[k] * normal();
    nodes_.push_back(next);
  }
}

std::array<double, 3> Turbulence::unit_processes(double time) const {
  const double x = std::max(time, 0.0) / step_;
  auto i = static_cast<long long>(std::floor(x));
  double f = x - static_cast<double>(i);
  if (i < first_) {  // before the accepted step's cell: dropped, hold the oldest node
    i = first_;
    f = 0.0;
  }
  generate_through(i + 1);
  const Node& a = nodes_[static_cast<std::size_t>(i - first_)];
  const Node& b = nodes_[static_cast<std::size_t>(i - first_ + 1)];
  return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
}

void Turbulence::sample(const Vec3&, double time, EnvironmentSample& s) const {
  if (factor_ == 0.0) return;
  const std::array<double, 3> x = unit_processes(time);
  // Wind axes: u along the horizontal wind already in the sample, v 90 deg clockwise from
  // it seen from above (to its right), w up.
  const double wn = s.wind_ned.x(), we = s.wind_ned.y();
  const double speed = std::hypot(wn, we);
  double un = 1.0, ue = 0.0, su, sv, sw;
  if (relative_) {
    if (!(speed > 1e-9)) return;  // no wind, no turbulence relative to it
    un = wn / speed;
    ue = we / speed;
    su = scale_[0] * speed;
    sv = scale_[1] * speed;
    sw = scale_[2] * speed;
  } else {
    if (speed > 1e-9) {
      un = wn / speed;
      ue = we / speed;
    }
    su = scale_[0];
    sv = scale_[1];
    sw = scale_[2];
  }
  const double du = factor_ * su * x[0], dv = factor_ * sv * x[1], dw = factor_ * sw * x[2];
  // Right of (un, ue) in NED seen from above (x north, y east): (-ue, un).
  s.wind_ned.x() += du * un - dv * ue;
  s.wind_ned.y() += du * ue + dv * un;
  s.wind_ned.z() -= dw;  // up is -z
}

void Turbulence::advance(double time) {
  factor_ = pending_factor_;
  // Keep the nodes from the accepted time's cell on: later samples are never earlier.
  const auto keep = static_cast<long long>(std::floor(std::max(time, 0.0) / step_));
  generate_through(keep + 1);
  while (first_ < keep) {
    nodes_.pop_front();
    ++first_;
  }
}

}  // namespace pasim::plugins

PASIM_PLUGIN(pasim::plugins::Turbulence, "1.0",
             "Seeded first-order (Ornstein-Uhlenbeck) turbulence, longitudinal, lateral and vertical to the wind")
