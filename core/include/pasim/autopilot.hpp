// Controllers of adjustments (thesis 3.5): scripts, PID, heel controller, LQR...
// Each owns a set of the boat's adjustments and sets their demands every step; the
// host then applies the adjustment's range and maximum rate.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "pasim/api.hpp"
#include "pasim/binding.hpp"
#include "pasim/state.hpp"

namespace pasim {

// The boat's forces at the controlled (accepted) state with trial adjustments, for a
// controller that solves for its settings each step (thesis 3.7.3: rudder, crew and
// flat "adjusted in every time-step to maintain the total moments around the X-axis
// and Z-axis equal to zero"). Evaluating it runs every force model once with the mass
// model of the trial adjustments (a moved crew moves the centre of gravity); it
// changes nothing in the run.
class BOOST_SYMBOL_VISIBLE BalanceProbe {
 public:
  virtual ~BalanceProbe() = default;
  struct Balance {
    // The net generalised force, body axes, moment about the body origin: the force
    // models' total less the velocity-dependent inertial terms (Coriolis, centripetal,
    // the added mass's Munk moment; Fossen 2011, eq. 6.43), so it is zero at a steady
    // state and accelerates the boat otherwise.
    Wrench wrench;
    MassProperties mass;   // of the trial adjustments
    // The moment about the centre of gravity (N*m, body axes).
    Vec3 moment_about_cg() const { return wrench.moment - mass.centre_of_gravity.cross(wrench.force); }
  };
  // `adjustments`: one value per boat adjustment (AdjustmentValues order), SI.
  virtual Balance at(std::span<const double> adjustments) const = 0;
};

struct ControlInput {
  double time = 0.0;                     // s
  double dt = 0.0;                       // s, control period
  const RigidBodyState& state;           // accepted state
  const EnvironmentSample& at_boat;      // environment at the boat's reference point
  AdjustmentValues adjustments;          // all current adjustment values
  const BalanceProbe* balance = nullptr;  // the forces at this state for trial adjustments (null: none)
};

class BOOST_SYMBOL_VISIBLE Autopilot : public Plugin {
 public:
  static constexpr PluginKind plugin_kind = PluginKind::autopilot;
  // The adjustments this controller owns, by name (one owner per adjustment per run).
  virtual std::vector<std::string> owned_adjustments() const = 0;
  virtual void bind(const BindingContext& /*context*/) {}
  virtual void reset() {}
  // Writes one demand per owned adjustment, in the order of owned_adjustments().
  virtual void control(const ControlInput& input, std::span<double> demands) = 0;
};

}  // namespace pasim
