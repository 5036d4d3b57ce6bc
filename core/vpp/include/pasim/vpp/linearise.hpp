// Linearisation of the dynamic model about a steady state (issue 7): the continuous-
// time linear model
//
//   dx' = A dx + B du,   A = df/dx, B = df/du at (x0, u0),
//
// of the host's equations of motion x' = f(x, u) (host::Simulation::equations(), the
// same force plugins and rigid-body equations as a run), on a chosen subset of the 12
// packed states (position NED, heel/pitch/heading, u v w, p q r) with chosen
// adjustments as the inputs, treated as direct inputs (in a run the host also
// rate-limits them). The derivatives are central differences with steps scaled per
// variable, h_i = eps^(1/3) max(|x_i|, typ_i) (Dennis & Schnabel, "Numerical Methods
// for Unconstrained Optimization and Nonlinear Equations", SIAM 1996, sec. 5.6;
// Nocedal & Wright, "Numerical Optimization", 2nd ed. 2006, sec. 8.1:
// the truncation error O(h^2) balances the rounding error O(eps/h) at h ~ eps^(1/3)).
//
// The states left out are held at the operating point. North and east are neutral (a
// steady sailing state is not an equilibrium in position, and nothing in a steady wind
// depends on where the boat is); the heading is not (turning changes the apparent
// wind). The residual f(x0, u0) of the kept states says whether the operating point is
// an equilibrium in them.
#pragma once

#include <array>
#include <complex>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "pasim/state.hpp"
#include "pasim/state_coordinates.hpp"
#include "pasim/units.hpp"
#include "pasim/vpp/equilibrium.hpp"

namespace pasim::host {
class PluginHost;
class Simulation;
struct ScenarioSpec;
struct BoatSpec;
}  // namespace pasim::host

namespace pasim::vpp {

// The packed state's coordinates by name (pasim/state_coordinates.hpp: state_names,
// state_unit, state_dimension, is_angle_state, shared with the lqr autopilot).
using pasim::state_names;
using pasim::state_unit;
using pasim::state_dimension;
using pasim::is_angle_state;
// Index in the packed state of a name in state_names; throws ConfigError naming the
// allowed names otherwise.
int state_index(std::string_view name);

// The point to linearise about: the state and every adjustment of the boat (SI, in
// the boat file's order).
struct OperatingPoint {
  RigidBodyState state;
  std::vector<double> adjustments;
};

struct LinearModelSpec {
  std::vector<int> states;           // packed-state indices, in the model's order
  std::vector<std::string> inputs;   // adjustment names
  // eps^(1/3) (Dennis & Schnabel sec. 5.6); larger for models with noise or kinks.
  double relative_step = 6.0555e-6;
};

struct LinearModel {
  std::vector<int> states;
  std::vector<std::string> state_names;
  std::vector<std::string> inputs;
  std::vector<std::size_t> input_indices;  // in the boat's adjustments
  Eigen::MatrixXd a, b;                    // SI
  Eigen::VectorXd x0, u0;                  // the operating point on the kept states and inputs
  Eigen::VectorXd residual;                // f(x0, u0) on the kept states (0 at an equilibrium)
  OperatingPoint point;
};

// One mode of x' = A x: a real eigenvalue or one of a complex pair (the one with
// positive imaginary part is reported).
struct Mode {
  std::complex<double> eigenvalue;
  Eigen::VectorXcd eigenvector;
  double natural_frequency = 0.0;  // rad/s, |lambda|
  double damping_ratio = 0.0;      // -Re(lambda) / |lambda| (negative: unstable)
  double period = 0.0;             // s, 2 pi / Im(lambda); 0 for a real eigenvalue
  double time_constant = 0.0;      // s, -1/Re(lambda) (negative: the e-folding time of a divergence)
  bool oscillatory() const { return eigenvalue.imag() != 0.0; }
  bool stable() const { return eigenvalue.real() < 0.0; }
  // The states that dominate the eigenvector, each scaled by its typical size (so that
  // a radian of heel and a metre per second compare), largest first: "heel 1.00, p 0.62".
  std::string description;
};

// Eigen-decomposition of A (Eigen::EigenSolver: Hessenberg reduction and the shifted
// QR algorithm, Golub & Van Loan, "Matrix Computations", 4th ed. 2013, sec. 7.5),
// sorted from the least stable. `names` label the states, `scales` their typical sizes.
std::vector<Mode> modes(const Eigen::MatrixXd& a, const std::vector<std::string>& names,
                        const Eigen::VectorXd& scales);
// The states that dominate an eigenvector, each component divided by its state's
// typical size and normalised to the largest; those above 0.3, at most three.
std::string dominant_states(const Eigen::VectorXcd& vector, const std::vector<std::string>& names,
                            const Eigen::VectorXd& scales);
// Typical size of each packed state (for step sizes and mode descriptions): 0.1 m,
// 0.05 rad, 1 m/s, 0.1 rad/s.
double typical_size(int index);

// The dynamic model of a boat in a steady wind of `tws` from `twa` (relative to heading
// 0, as the static VPP blows it), with the trims held, free in `free_dofs` (locked DOFs
// keep their rates and angles, as in a run).
class Linearisation {
 public:
  Linearisation(const std::filesystem::path& boat_file, host::PluginHost& host, const EquilibriumSpec& spec,
                std::array<bool, 6> free_dofs = {true, true, true, true, true, true});
  ~Linearisation();

  const host::BoatSpec& boat() const;
  // The adjustments with the spec's trims (the boat's initial values otherwise).
  const std::vector<double>& held_adjustments() const { return held_; }
  // The operating point of a solved equilibrium: its state, and the held adjustments
  // with the solved rudder, roll and depower adjustments.
  OperatingPoint operating_point(const EquilibriumResult& result) const;

  // x' = f(x, u): the 12 packed derivatives at `point`.
  Eigen::VectorXd derivative(const OperatingPoint& point);
  // A, B about `point`. Throws ConfigError for an unknown adjustment or state, an
  // adjustment given twice, or no states.
  LinearModel linearise(const OperatingPoint& point, const LinearModelSpec& spec);

 private:
  EquilibriumSpec spec_;
  std::unique_ptr<host::ScenarioSpec> scenario_;
  std::unique_ptr<host::Simulation> simulation_;
  std::vector<double> held_;
};

// The model with the inputs as states and their rates as the inputs, for a design that
// sees the adjustments' rate limits (weights on the rates):
//   [dx; du]' = [[A, B], [0, 0]] [dx; du] + [0; I] v,   v = du'.
// Its states are the model's followed by the inputs (named as the adjustments).
struct RateAugmented {
  Eigen::MatrixXd a, b;
  std::vector<std::string> names;
};
RateAugmented with_input_rates(const LinearModel& model);

struct LqrResult;

// The gain file of the lqr autopilot (plugins/autopilots/lqr/README.md): the boat's
// name and mass, the wind, the states with x0, the inputs with u0 and range, K (one row
// per input), dt, and for reference the weights and the closed-loop z. SI throughout.
// `input_rates`: K is for the rate-augmented model (columns: the states, then the
// inputs; rows: the inputs' rates).
void write_gain_file(const std::filesystem::path& file, const host::BoatSpec& boat, const EquilibriumSpec& spec,
                     const std::string& mode, const LinearModel& model, const LqrResult& lqr, const Eigen::MatrixXd& q,
                     const Eigen::MatrixXd& r, bool input_rates = false);

}  // namespace pasim::vpp
