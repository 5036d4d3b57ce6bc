// The trim-to-balance controller of thesis 3.7.3: "a set of settings (rudder angle,
// crew position and flat sail trim setting) were adjusted in every time-step to
// maintain the total moments around the X-axis (Mxx) and Z-axis (Mzz) equal to zero".
//
// Each control step it solves, at the accepted state, for the settings that make the
// roll and yaw moments about the centre of gravity equal their demands, by Newton's
// method on the host's BalanceProbe (the boat's forces for trial settings). Each axis
// has a list of settings in order of use: the first moves until it reaches the end of
// its range, then it is held there and the next one moves (the crew hikes out, then
// the sail flattens); a later setting otherwise stays at its preferred value (full
// power). The demands are zero (the thesis's scheme) or, with a stiffness and a
// damping, a moment that holds the heel and the heading at their targets as well:
//   M_x = -k_phi (phi - phi_ref) - c_phi p,   M_z = -k_psi (psi - psi_ref) - c_psi r,
// computed-torque control (Slotine & Li, "Applied nonlinear control", 1991, section
// 9.1): with a free roll or yaw DOF, zero moment alone leaves the angle adrift.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pasim/plugin.hpp"

namespace pasim::plugins {

class TrimToBalance final : public Autopilot {
 public:
  static ParameterSchema schema();
  explicit TrimToBalance(const Parameters& parameters);
  std::vector<std::string> owned_adjustments() const override;
  void bind(const BindingContext& context) override;
  void reset() override;
  void control(const ControlInput& input, std::span<double> demands) override;

  // The moment demands (N*m) of axis 0 (roll) and 1 (yaw) at a state.
  double moment_demand(std::size_t axis, const RigidBodyState& state) const;
  // The setting of each axis that moved last step (index in its list).
  std::size_t active_setting(std::size_t axis) const { return axes_[axis].active; }

 private:
  struct Setting {
    std::string name;
    std::size_t index = 0;  // in the boat's adjustments
    double minimum = 0.0, maximum = 0.0;
    std::optional<double> preferred;  // SI; unset: the value at the first step
    double step = 0.0;                // finite-difference step, SI
    SourceLocation where;
  };
  struct Axis {
    std::vector<Setting> settings;
    std::size_t active = 0;
    double stiffness = 0.0, damping = 0.0, target = 0.0;  // N*m/rad, N*m*s/rad, rad
  };
  std::vector<Axis> axes_;  // roll, yaw (an axis with no settings is not balanced)
  double tolerance_ = 0.0;  // N*m
  int iterations_ = 0;
  bool targets_given_[2] = {false, false};
  bool started_ = false;
  std::vector<double> trial_;  // all adjustments, during a step's solve
};

}  // namespace pasim::plugins
