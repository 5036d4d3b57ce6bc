// Discrete-time linear-quadratic regulator for a sampled controller (issue 7; the
// thesis, 3.5.6 and chapter 6, suggests LQR/LQG where a PID cannot hold the unstable
// Moth).
//
// The continuous model x' = A x + B u is sampled with a zero-order hold on u over the
// control period dt,
//
//   x[k+1] = Ad x[k] + Bd u[k],   [[Ad, Bd], [0, I]] = exp([[A, B], [0, 0]] dt)
//
// (Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans.
// Automatic Control 23(3), 1978, sec. II; the exponential by scaling and squaring
// with Pade approximants, Higham, SIAM J. Matrix Anal. Appl. 26(4), 2005, as in
// Eigen's unsupported MatrixFunctions). The gain K of u = -K x minimises
// sum x'Qx + u'Ru; P is the stabilising solution of the discrete algebraic Riccati
// equation (DARE)
//
//   P = Ad'P Ad - Ad'P Bd (R + Bd'P Bd)^-1 Bd'P Ad + Q,   K = (R + Bd'P Bd)^-1 Bd'P Ad
//
// solved by the structure-preserving doubling algorithm (SDA: Chu, Fan, Lin & Wang,
// "Structure-preserving algorithms for periodic discrete-time algebraic Riccati
// equations", Int. J. Control 77(8), 2004; convergence: Lin & Xu, SIAM J. Matrix Anal.
// Appl. 28(1), 2006), which converges quadratically when (Ad, Bd) is stabilisable and
// (Ad, Q^1/2) detectable.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace pasim::vpp {

// The pair is not stabilisable, Q or R is not admissible, or the Riccati iteration
// found no stabilising solution. The message names the mode and its states.
class LqrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DiscreteModel {
  Eigen::MatrixXd a, b;  // Ad, Bd
  double dt = 0.0;
};

// exp(M), M square (Higham 2005 scaling and squaring).
Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& m);
// Zero-order-hold sampling (Van Loan 1978). Throws std::invalid_argument for dt <= 0 or
// mismatched sizes.
DiscreteModel zero_order_hold(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double dt);

struct RiccatiOptions {
  double tolerance = 1e-13;  // relative change of P between doubling steps
  int max_iterations = 100;  // doubling steps (each doubles the horizon: 2^100 samples)
};

struct LqrResult {
  Eigen::MatrixXd k;  // gain, u = -K x (inputs x states)
  Eigen::MatrixXd p;  // the stabilising DARE solution
  DiscreteModel model;
  Eigen::VectorXcd closed_loop;             // eigenvalues z of Ad - Bd K
  Eigen::VectorXcd closed_loop_continuous;  // log(z) / dt, for comparison with the open-loop modes
  double residual = 0.0;                    // ||DARE(P)||_F / max(1, ||P||_F)
  int iterations = 0;
};

// The DARE's residual P - (Ad'P Ad - Ad'P Bd (R + Bd'P Bd)^-1 Bd'P Ad + Q) (Frobenius norm).
double riccati_residual(const DiscreteModel& model, const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                        const Eigen::MatrixXd& p);

// `names` (optional, one per state) label the states in error messages.
// Throws LqrError: R not symmetric positive definite, Q not symmetric positive
// semi-definite, an unstable or neutral mode that the inputs cannot reach (the
// Popov-Belevitch-Hautus test, rank [zI - Ad, Bd] < n for |z| >= 1; Hautus 1969), or no
// convergence to a stabilising solution (a mode on the unit circle not seen by Q).
LqrResult discrete_lqr(const DiscreteModel& model, const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                       const std::vector<std::string>& names = {}, const RiccatiOptions& options = {});

// Sampling and regulator in one: zero_order_hold then discrete_lqr.
LqrResult discrete_lqr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double dt, const Eigen::MatrixXd& q,
                       const Eigen::MatrixXd& r, const std::vector<std::string>& names = {},
                       const RiccatiOptions& options = {});

}  // namespace pasim::vpp
