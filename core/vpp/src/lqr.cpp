#include "pasim/vpp/lqr.hpp"

#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>
#include <fmt/format.h>

namespace pasim::vpp {

namespace {
// The states that dominate a (complex) vector, for messages.
std::string dominant(const Eigen::VectorXcd& v, const std::vector<std::string>& names) {
  const Eigen::Index n = v.size();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return std::abs(v[i]) > std::abs(v[j]); });
  const double largest = n ? std::abs(v[order[0]]) : 0.0;
  std::string out;
  for (Eigen::Index i : order) {
    if (std::abs(v[i]) < 0.3 * largest) break;
    if (!out.empty()) out += ", ";
    out += static_cast<std::size_t>(i) < names.size() ? names[static_cast<std::size_t>(i)] : fmt::format("x{}", i);
  }
  return out;
}
}  // namespace

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& m) {
  if (m.rows() != m.cols()) throw std::invalid_argument("matrix_exponential: the matrix must be square");
  return m.exp();
}

DiscreteModel zero_order_hold(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("zero_order_hold: the sample period must be > 0");
  if (a.rows() != a.cols() || b.rows() != a.rows())
    throw std::invalid_argument("zero_order_hold: A must be n x n and B n x m");
  const Eigen::Index n = a.rows(), m = b.cols();
  // Van Loan (1978), sec. II: exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]].
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = a * dt;
  augmented.topRightCorner(n, m) = b * dt;
  const Eigen::MatrixXd e = matrix_exponential(augmented);
  return {e.topLeftCorner(n, n), e.topRightCorner(n, m), dt};
}

double riccati_residual(const DiscreteModel& model, const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                        const Eigen::MatrixXd& p) {
  const Eigen::MatrixXd& a = model.a;
  const Eigen::MatrixXd& b = model.b;
  const Eigen::MatrixXd s = r + b.transpose() * p * b;
  const Eigen::MatrixXd bpa = b.transpose() * p * a;
  const Eigen::MatrixXd rhs = a.transpose() * p * a - bpa.transpose() * s.ldlt().solve(bpa) + q;
  return (p - rhs).norm();
}

LqrResult discrete_lqr(const DiscreteModel& model, const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                       const std::vector<std::string>& names, const RiccatiOptions& options) {
  const Eigen::MatrixXd& a = model.a;
  const Eigen::MatrixXd& b = model.b;
  const Eigen::Index n = a.rows(), m = b.cols();
  if (a.cols() != n || b.rows() != n || q.rows() != n || q.cols() != n || r.rows() != m || r.cols() != m)
    throw std::invalid_argument("discrete_lqr: sizes must be A n x n, B n x m, Q n x n, R m x m");
  if (n == 0 || m == 0) throw LqrError("LQR: give at least one state and one input");
  // Weights: R symmetric positive definite, Q symmetric positive semi-definite.
  const double qs = std::max(1.0, q.norm()), rs = std::max(1.0, r.norm());
  if ((q - q.transpose()).norm() > 1e-12 * qs) throw LqrError("LQR: Q must be symmetric");
  if ((r - r.transpose()).norm() > 1e-12 * rs) throw LqrError("LQR: R must be symmetric");
  if (Eigen::LLT<Eigen::MatrixXd>(r).info() != Eigen::Success || r.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff() <= 0.0)
    throw LqrError("LQR: R must be positive definite (a positive weight on every input)");
  if (q.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff() < -1e-12 * qs)
    throw LqrError("LQR: Q must be positive semi-definite");

  // Stabilisability (PBH, Hautus 1969): every mode with |z| >= 1 must be reachable,
  // rank [zI - Ad, Bd] = n; tested by the smallest singular value.
  const Eigen::EigenSolver<Eigen::MatrixXd> open(a);
  const double scale = std::max({1.0, a.norm(), b.norm()});
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> z = open.eigenvalues()[k];
    if (std::abs(z) < 1.0 - 1e-9) continue;
    Eigen::MatrixXcd pbh(n, n + m);
    pbh.leftCols(n) = z * Eigen::MatrixXcd::Identity(n, n) - a.cast<std::complex<double>>();
    pbh.rightCols(m) = b.cast<std::complex<double>>();
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(pbh);
    if (svd.singularValues()[n - 1] < 1e-9 * scale) {
      const std::complex<double> s = std::log(z) / model.dt;
      throw LqrError(fmt::format("LQR: the pair (A, B) is not stabilisable: the {} mode z = {:.6g}{:+.6g}i (s = {:.4g}{:+.4g}i "
                                 "/s; states {}) cannot be moved by the inputs; drop those states or add an input",
                                 std::abs(z) > 1.0 + 1e-9 ? "unstable" : "neutral", z.real(), z.imag(), s.real(), s.imag(),
                                 dominant(open.eigenvectors().col(k), names)));
    }
  }

  // SDA (Chu et al. 2004, algorithm for the DARE; Lin & Xu 2006, eq. 1.6):
  //   A0 = Ad, G0 = Bd R^-1 Bd', H0 = Q;  W = I + G H,
  //   A+ = A W^-1 A,  G+ = G + A W^-1 G A',  H+ = H + A' H W^-1 A;  H -> P.
  Eigen::MatrixXd ak = a;
  Eigen::MatrixXd gk = b * r.ldlt().solve(b.transpose());
  Eigen::MatrixXd hk = q;
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  LqrResult result;
  result.model = model;
  bool converged = false;
  for (int it = 1; it <= options.max_iterations; ++it) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> w(identity + gk * hk);
    const Eigen::MatrixXd w_a = w.solve(ak);                          // W^-1 A
    const Eigen::MatrixXd w_g = w.solve(gk);                          // W^-1 G
    // H W^-1 = (W'^-1 H)' with W' = I + H G (G, H symmetric).
    const Eigen::MatrixXd h_w = Eigen::PartialPivLU<Eigen::MatrixXd>(identity + hk * gk).solve(hk).transpose();
    Eigen::MatrixXd a_next = ak * w_a;
    Eigen::MatrixXd g_next = gk + ak * w_g * ak.transpose();
    Eigen::MatrixXd h_next = hk + ak.transpose() * h_w * ak;
    g_next = 0.5 * (g_next + g_next.transpose()).eval();
    h_next = 0.5 * (h_next + h_next.transpose()).eval();
    if (!h_next.allFinite()) break;
    const double change = (h_next - hk).norm();
    ak = std::move(a_next);
    gk = std::move(g_next);
    hk = std::move(h_next);
    result.iterations = it;
    if (change <= options.tolerance * std::max(1.0, hk.norm())) {
      converged = true;
      break;
    }
  }
  if (!converged)
    throw LqrError(fmt::format("LQR: the Riccati doubling iteration did not converge in {} steps (a mode on the unit "
                               "circle that Q does not weight?)",
                               options.max_iterations));
  result.p = hk;
  const Eigen::MatrixXd s = r + b.transpose() * hk * b;
  result.k = s.ldlt().solve(b.transpose() * hk * a);
  const Eigen::MatrixXd closed = a - b * result.k;
  const Eigen::EigenSolver<Eigen::MatrixXd> cl(closed);
  result.closed_loop = cl.eigenvalues();
  result.closed_loop_continuous.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) result.closed_loop_continuous[k] = std::log(result.closed_loop[k]) / model.dt;
  result.residual = riccati_residual(model, q, r, hk) / std::max(1.0, hk.norm());
  const double radius = result.closed_loop.cwiseAbs().maxCoeff();
  if (!(radius < 1.0)) {
    Eigen::Index worst = 0;
    result.closed_loop.cwiseAbs().maxCoeff(&worst);
    throw LqrError(fmt::format("LQR: no stabilising solution: closed-loop |z| = {:.6g} (states {}); is (A, Q) detectable?",
                               radius, dominant(cl.eigenvectors().col(worst), names)));
  }
  return result;
}

LqrResult discrete_lqr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double dt, const Eigen::MatrixXd& q,
                       const Eigen::MatrixXd& r, const std::vector<std::string>& names, const RiccatiOptions& options) {
  return discrete_lqr(zero_order_hold(a, b, dt), q, r, names, options);
}

}  // namespace pasim::vpp
