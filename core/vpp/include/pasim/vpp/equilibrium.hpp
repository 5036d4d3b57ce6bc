// Equilibrium of a boat in a steady true wind (thesis eq. 3.1): the forces and moments
// of the selected DOFs balance, solved for boat speed, leeway, sinkage (or ride
// height), heel, pitch and the rudder, with the trims held. The model is the dynamic
// one: the same boat file, force plugins and rigid-body equations as a time-domain
// run, evaluated at a steady state (no rates, horizontal velocity), so a static
// solution seeds a dynamic run exactly.
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pasim/state.hpp"
#include "pasim/vpp/nonlinear_solver.hpp"

namespace pasim::host {
class PluginHost;
class Simulation;
struct ScenarioSpec;
}  // namespace pasim::host

namespace pasim::vpp {

// The balances (equations) and their unknowns, in the order of the state's DOFs:
// surge - boat speed u, sway - leeway (v), heave - sinkage z, roll - heel,
// pitch - pitch, yaw - the rudder adjustment.
enum Balance { surge, sway, heave, roll, pitch, yaw };

struct EquilibriumSpec {
  double tws = 0.0;  // m/s, true wind speed
  double twa = 0.0;  // rad, true wind angle from the bow, positive from starboard
  std::array<bool, 6> balances{true, false, false, false, false, false};
  std::string rudder;  // adjustment that balances yaw (required with balances[yaw])
  // With balances[roll]: the adjustment that balances roll (the crew's y, thesis 3.7.3)
  // with the heel held at `heel`; empty: the heel itself is the unknown.
  std::string roll_adjustment;
  // With a roll adjustment: the sail's depower (flat, reef) that balances roll once the
  // crew is at the end of its range (the sailor hikes fully, then flattens the sail, as
  // a real crew does and as VPPs with a flat parameter do (Kerwin 1978, "A velocity
  // prediction program for ocean racing yachts", MIT report 78-11); empty: none.
  std::string depower_adjustment;
  double heel = 0.0;  // rad, the held heel (used when roll is not solved by the heel)
  double max_heel = 0.0;  // rad; > 0: an equilibrium heeled beyond it is not sailable (within_ranges false)
  std::vector<std::pair<std::string, double>> trims;  // adjustments held (SI)
};

// The name of the held heel as a trim (Equilibrium::set_trim).
inline constexpr const char* held_heel_trim = "heel";

// A starting point (warm start): the unknowns as a state plus the rudder.
struct EquilibriumGuess {
  double speed = 1.0, leeway = 0.0, sinkage = 0.0, heel = 0.0, pitch = 0.0, rudder = 0.0;
  double roll_trim = 0.0;  // the roll adjustment's value (SI), when it balances roll
  // The depower adjustment's value (SI); NaN: its held trim.
  double depower_trim = std::numeric_limits<double>::quiet_NaN();
};

struct EquilibriumResult {
  EquilibriumGuess solution;
  RigidBodyState state;        // the steady state (heading 0, rates zero)
  std::array<double, 6> accelerations{};  // residual body accelerations (m/s^2, rad/s^2)
  NonlinearResult solver;
  bool converged = false;
  // The depower adjustment balances roll (the crew at the end of its range).
  bool depowered = false;
  // The adjustments solved for (rudder, roll adjustment) lie within their ranges and
  // the heel within max_heel: a converged equilibrium outside them is not sailable
  // (crew limits, rudder stops, heel limit).
  bool within_ranges = true;
};

class Equilibrium {
 public:
  // Loads the boat (with `host`'s plugins) in a steady wind of `spec.tws` from
  // `spec.twa`. Throws ConfigError for an unknown adjustment or a yaw balance without a
  // rudder.
  Equilibrium(const std::filesystem::path& boat_file, host::PluginHost& host, EquilibriumSpec spec);
  ~Equilibrium();

  EquilibriumResult solve(const EquilibriumGuess& guess);
  // The residual body accelerations (u', v', w', p', q', r') at a guess.
  std::array<double, 6> accelerations(const EquilibriumGuess& guess);

  // Trims: an adjustment's value (SI) and its range in the boat file, or the held heel
  // (held_heel_trim, when the boat has no adjustment of that name; its range is
  // +-max_heel), which a sailor chooses too (a Moth's windward heel). Throws
  // ConfigError for an unknown name, or for the heel when it is not held by a roll
  // adjustment with a heel limit.
  void set_trim(const std::string& adjustment, double value);
  double trim(const std::string& adjustment) const;
  std::pair<double, double> trim_range(const std::string& adjustment) const;
  const EquilibriumSpec& spec() const { return spec_; }

 private:
  RigidBodyState state_of(const EquilibriumGuess& guess) const;
  EquilibriumResult solve(const EquilibriumGuess& guess, const std::vector<int>& dofs);
  EquilibriumResult solve_staged(const EquilibriumGuess& guess, const std::vector<int>& dofs);
  EquilibriumResult solve_depowered(const EquilibriumGuess& guess, const std::vector<int>& dofs);
  bool inside(std::size_t adjustment, double value) const;
  bool is_held_heel(const std::string& name) const;
  std::size_t index_of(const std::string& adjustment) const;
  EquilibriumSpec spec_;
  std::unique_ptr<host::ScenarioSpec> scenario_;
  std::unique_ptr<host::Simulation> simulation_;
  std::vector<double> adjustments_;
  std::size_t rudder_index_ = 0, roll_index_ = 0, depower_index_ = 0;
  bool has_rudder_ = false, has_roll_adjustment_ = false, has_depower_ = false;
  bool roll_by_depower_ = false;  // in the current solve, the depower is the roll unknown
  double depower_held_ = 0.0;     // the depower adjustment's trim (full power for this point)
  std::optional<EquilibriumGuess> held_roll_solution_;  // a staged solve's first stage, this solve
};

}  // namespace pasim::vpp
