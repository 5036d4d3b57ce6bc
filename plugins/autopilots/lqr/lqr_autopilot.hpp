// Discrete linear-quadratic regulator about a steady state (issue 7; docs/control.md):
//
//   u = u0 - K (x - x0)
//
// on the states and inputs of a gain file written by `pasim linearise` (the static
// VPP's equilibrium x0, u0 and the gain K of the sampled DARE), recomputed every `dt`
// of the gain file and held in between (the zero-order hold the gain was designed
// for), each input clamped to its range (the host then applies the range and rate
// limits too). Angles (heel, pitch, heading) are differenced on the circle; the
// heading reference may be moved (`heading:`) when the run's wind comes from another
// direction than the equilibrium's (heading 0, wind from the TWA).
//
// A gain file with `input_rates: true` was designed with the adjustments as states and
// their rates as inputs (`pasim linearise --input-rates`): every dt the rates
//   v = -K [x - x0; u - u0]   (u the adjustments' values now)
// are held, and each run step demands u + v (time since the update + step), the ramp
// the design assumed.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pasim/plugin.hpp"
#include "pasim/state_coordinates.hpp"

namespace pasim::plugins {

class LqrAutopilot final : public Autopilot {
 public:
  // The packed state's coordinates, as gain files name them: pasim/state_coordinates.hpp.
  struct Input {
    std::string name;
    double u0 = 0.0, minimum = 0.0, maximum = 0.0;  // SI
    units::Dimension dimension;
    SourceLocation where;
    std::string u0_text;  // inline parameters: parsed at bind, in the adjustment's dimension
    SourceLocation u0_where;
  };

  static ParameterSchema schema();
  explicit LqrAutopilot(const Parameters& parameters);
  std::vector<std::string> owned_adjustments() const override;
  void bind(const BindingContext& context) override;
  void reset() override;
  void control(const ControlInput& input, std::span<double> demands) override;

  // The demands for state `s` (before holding between control periods); with input
  // rates, the rates v for the inputs' values `u`.
  std::vector<double> law(const RigidBodyState& s, std::span<const double> u = {}) const;
  bool input_rates() const noexcept { return input_rates_; }
  const Eigen::MatrixXd& gain() const noexcept { return k_; }
  const std::vector<int>& states() const noexcept { return states_; }
  const Eigen::VectorXd& x0() const noexcept { return x0_; }
  const std::vector<Input>& inputs() const noexcept { return inputs_; }
  double period() const noexcept { return dt_; }

 private:
  void read_gain_file(const std::filesystem::path& file);
  void read_inline(const Parameters& parameters);
  std::vector<int> states_;
  Eigen::VectorXd x0_;
  std::vector<Input> inputs_;
  Eigen::MatrixXd k_;
  double dt_ = 0.0, boat_mass_ = 0.0;
  std::string boat_;
  bool input_rates_ = false;
  std::vector<std::size_t> indices_;  // of the inputs among the boat's adjustments
  std::vector<double> start_;         // input values at the last update (rate design)
  SourceLocation dt_where_, mass_where_;
  // Run state: steps since the last update, the held demands.
  long long steps_per_update_ = 0, step_ = 0;
  std::vector<double> held_;
};

}  // namespace pasim::plugins
