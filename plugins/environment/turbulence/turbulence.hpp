// Stochastic wind turbulence: three independent first-order Gauss-Markov
// (Ornstein-Uhlenbeck) processes, longitudinal, lateral and vertical to the wind already
// in the sample, each with its intensity and integral time scale. A modifier: list it
// after the base wind (and after wind_gradient, README.md). Generated on a fixed time
// grid from a seed by the exact discretisation of Gillespie (1996), so the wind does not
// depend on the simulation's step or integrator; linear between grid nodes.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <random>

#include "pasim/plugin.hpp"

namespace pasim::plugins {

class Turbulence final : public Environment {
 public:
  static ParameterSchema schema();
  explicit Turbulence(const Parameters& parameters);
  void sample(const Vec3& point_ned, double time, EnvironmentSample& sample) const override;
  void advance(double time) override;

  // The unit-variance processes (u, v, w) at `time`, linear between grid nodes. Not
  // thread-safe: nodes beyond those made are generated on demand (the same ones
  // whenever they are made, so the result depends only on the seed and the time).
  std::array<double, 3> unit_processes(double time) const;
  double grid_step() const { return step_; }
  const std::array<double, 3>& time_scales() const { return time_scale_; }
  // Nodes held in memory (the accepted time's cell onwards).
  std::size_t nodes_held() const { return nodes_.size(); }

  // Operator override: scale every component's intensity (or sigma) by `factor` from the
  // next accepted step on (1: as configured, 0: no turbulence).
  void set_intensity_factor(double factor) { pending_factor_ = factor; }

 private:
  using Node = std::array<double, 3>;
  void generate_through(long long index) const;  // nodes up to `index`
  double normal() const;                          // Box-Muller on the engine's doubles

  std::array<double, 3> time_scale_{}, rho_{}, innovation_{};
  std::array<double, 3> scale_{};  // intensity (relative) or sigma (m/s)
  bool relative_ = true;
  double step_ = 0.05;
  double factor_ = 1.0;
  std::atomic<double> pending_factor_{1.0};  // set by an operator, taken in advance()
  mutable std::mt19937_64 engine_;
  mutable bool has_spare_ = false;
  mutable double spare_ = 0.0;
  mutable std::deque<Node> nodes_;  // nodes_[k] is grid node first_ + k
  mutable long long first_ = 0;
};

}  // namespace pasim::plugins
