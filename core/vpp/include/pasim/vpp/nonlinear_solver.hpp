// The equilibrium solver of the static VPP (thesis eq. 3.1): F(x) = 0 for a few
// unknowns (boat speed, leeway, heel, pitch, sinkage, rudder...), solved by SUNDIALS
// KINSOL's Newton iteration with a line search (Dennis & Schnabel's backtracking,
// KINSOL user guide 6.4, section 2.1 "KIN_LINESEARCH") and a difference-quotient
// Jacobian, from a warm start. Unknowns and residuals are scaled by their typical
// sizes, so metres, radians and newtons mix.
#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

namespace pasim::vpp {

struct NonlinearOptions {
  Eigen::VectorXd unknown_scale;   // typical size of each unknown (empty: 1)
  Eigen::VectorXd residual_scale;  // typical size of each residual (empty: 1)
  double residual_tolerance = 1e-8;  // on the scaled residual's max norm
  double step_tolerance = 1e-12;     // on the scaled step
  long max_iterations = 100;
  // Longest Newton step, in the scaled norm (KINSetMaxNewtonStep); 0: KINSOL's default
  // (1000 times the scaled start). A bound keeps the iteration near its start, where
  // a model with several equilibria has the one sought.
  double max_step = 0.0;
};

struct NonlinearResult {
  Eigen::VectorXd x;
  Eigen::VectorXd residual;
  double residual_norm = 0.0;  // max norm of the scaled residual at x
  long iterations = 0;
  long residual_evaluations = 0;
  bool converged = false;
  std::string message;  // KINSOL's return, in words
};

// Solves residual(x, f) = 0 from x0. `residual` must fill f (same size as x) and may
// return false for a point where the model cannot be evaluated (KINSOL then shortens
// the step). Never throws for a failed solve: the result says so.
NonlinearResult solve_nonlinear(const std::function<bool(const Eigen::VectorXd&, Eigen::VectorXd&)>& residual,
                                const Eigen::VectorXd& x0, const NonlinearOptions& options = {});

}  // namespace pasim::vpp
