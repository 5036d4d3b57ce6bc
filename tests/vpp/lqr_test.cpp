// Zero-order-hold sampling and the discrete LQR (core/vpp/lqr.hpp).
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "pasim/vpp/lqr.hpp"

using namespace pasim::vpp;

namespace {
Eigen::MatrixXd m1(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const LqrError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an LqrError";
  return {};
}
}  // namespace

TEST(ZeroOrderHold, TheDoubleIntegratorIsSampledExactly) {
  // x'' = u held over dt: Ad = [[1, dt], [0, 1]], Bd = [dt^2 / 2, dt] (Franklin, Powell &
  // Workman, "Digital Control of Dynamic Systems", 3rd ed. 1998, ch. 4).
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const double dt = 0.1;
  const DiscreteModel d = zero_order_hold(a, b, dt);
  Eigen::MatrixXd ad(2, 2), bd(2, 1);
  ad << 1, dt, 0, 1;
  bd << dt * dt / 2, dt;
  EXPECT_LT((d.a - ad).norm(), 1e-15);
  EXPECT_LT((d.b - bd).norm(), 1e-15);
  // A first-order lag x' = -2 x + 3 u: Ad = e^(-2 dt), Bd = 3 (1 - e^(-2 dt)) / 2.
  const DiscreteModel lag = zero_order_hold(m1(-2.0), m1(3.0), 0.25);
  EXPECT_NEAR(lag.a(0, 0), std::exp(-0.5), 1e-15);
  EXPECT_NEAR(lag.b(0, 0), 1.5 * (1.0 - std::exp(-0.5)), 1e-15);
  EXPECT_THROW(zero_order_hold(a, b, 0.0), std::invalid_argument);
}

TEST(DiscreteLqr, TheScalarRiccatiEquationHasItsClosedFormRoot) {
  // x[k+1] = 2 x + u, q = r = 1: p = 4p - 4p^2 / (1 + p) + 1, i.e. p^2 - 4p - 1 = 0,
  // p = 2 + sqrt 5; k = 2p / (1 + p); closed loop z = 2 - k = 2 / (1 + p).
  const DiscreteModel d{m1(2.0), m1(1.0), 1.0};
  const LqrResult r = discrete_lqr(d, m1(1.0), m1(1.0));
  const double p = 2.0 + std::sqrt(5.0);
  EXPECT_NEAR(r.p(0, 0), p, 1e-12);
  EXPECT_NEAR(r.k(0, 0), 2.0 * p / (1.0 + p), 1e-12);
  EXPECT_NEAR(r.closed_loop[0].real(), 2.0 / (1.0 + p), 1e-12);
  EXPECT_LT(r.residual, 1e-12);
}

TEST(DiscreteLqr, TheSampledDoubleIntegratorTendsToTheContinuousOptimum) {
  // Continuous double integrator, Q = diag(q, 0), R = 1: K = [sqrt q, sqrt(2 sqrt q)]
  // and the closed-loop poles have omega_n = q^(1/4), zeta = 1/sqrt 2 (Bryson & Ho,
  // "Applied Optimal Control", 1975, ch. 5; Anderson & Moore, "Optimal Control",
  // 1990). Sampled at dt, the discrete optimum (Q and R scaled alike, which
  // leaves K unchanged) is within O(dt) of it.
  Eigen::MatrixXd a(2, 2), b(2, 1), q = Eigen::MatrixXd::Zero(2, 2);
  a << 0, 1, 0, 0;
  b << 0, 1;
  q(0, 0) = 16.0;
  for (double dt : {0.1, 0.01, 0.001}) {
    const LqrResult r = discrete_lqr(a, b, dt, q, m1(1.0));
    EXPECT_LT(r.residual, 1e-9) << dt;
    EXPECT_LT((r.p - r.p.transpose()).norm(), 1e-9 * r.p.norm());
    EXPECT_GT(r.p.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0.0);
    EXPECT_LT(r.iterations, 40) << "doubling converges quadratically";
    const double tolerance = 2.0 * dt;  // relative
    EXPECT_NEAR(r.k(0, 0), 4.0, 4.0 * tolerance) << dt;
    EXPECT_NEAR(r.k(0, 1), std::sqrt(8.0), std::sqrt(8.0) * tolerance) << dt;
    for (Eigen::Index i = 0; i < 2; ++i) {
      const std::complex<double> s = r.closed_loop_continuous[i];
      EXPECT_NEAR(std::abs(s), 2.0, 2.0 * tolerance) << dt;
      EXPECT_NEAR(-s.real() / std::abs(s), 1.0 / std::sqrt(2.0), tolerance) << dt;
      EXPECT_LT(std::abs(r.closed_loop[i]), 1.0);
    }
  }
}

TEST(DiscreteLqr, ALargerProblemHasASmallRiccatiResidual) {
  // An unstable, lightly coupled 6-state, 2-input system (a roll-like divergence, an
  // oscillation and lags): the DARE residual, relative to ||P||, is below 1e-9 and the
  // closed loop is stable.
  Eigen::MatrixXd a(6, 6), b(6, 2);
  a << 0, 1, 0, 0, 0, 0,  //
      3, -0.2, 0.5, 0, 0, 0,  //
      0, 0, 0, 1, 0, 0,  //
      0, 0.1, -25, -1.5, 0, 0.3,  //
      0, 0, 0, 0, -0.5, 0,  //
      0, 0, 0, 0, 0.2, -4;
  b << 0, 0, 2, 0.1, 0, 0, 0.5, 1, 1, 0, 0, 3;
  const Eigen::MatrixXd q = Eigen::VectorXd::LinSpaced(6, 1.0, 6.0).asDiagonal();
  Eigen::MatrixXd r(2, 2);
  r << 2, 0.5, 0.5, 1;
  const LqrResult res = discrete_lqr(a, b, 0.05, q, r);
  EXPECT_LT(res.residual, 1e-9);
  EXPECT_LT(riccati_residual(res.model, q, r, res.p), 1e-9 * res.p.norm());
  EXPECT_LT(res.closed_loop.cwiseAbs().maxCoeff(), 1.0);
}

TEST(DiscreteLqr, AnUnreachableUnstableModeIsRefusedByName) {
  // x1 diverges (z = 1.1) and no input reaches it: not stabilisable.
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 1.1, 0, 0, 0.5;
  b << 0, 1;
  const std::string m = message([&] { discrete_lqr(DiscreteModel{a, b, 0.1}, Eigen::MatrixXd::Identity(2, 2), m1(1.0), {"heel", "p"}); });
  EXPECT_NE(m.find("not stabilisable"), std::string::npos) << m;
  EXPECT_NE(m.find("unstable mode z = 1.1"), std::string::npos) << m;
  EXPECT_NE(m.find("states heel"), std::string::npos) << m;
  // A neutral mode (z = 1: a heading the inputs do not turn) is refused too.
  a(0, 0) = 1.0;
  const std::string n = message([&] { discrete_lqr(DiscreteModel{a, b, 0.1}, Eigen::MatrixXd::Identity(2, 2), m1(1.0), {"heading", "p"}); });
  EXPECT_NE(n.find("neutral mode"), std::string::npos) << n;
}

TEST(DiscreteLqr, WeightsMustBeAdmissible) {
  const DiscreteModel d{m1(2.0), m1(1.0), 1.0};
  EXPECT_NE(message([&] { discrete_lqr(d, m1(1.0), m1(0.0)); }).find("R must be positive definite"), std::string::npos);
  EXPECT_NE(message([&] { discrete_lqr(d, m1(-1.0), m1(1.0)); }).find("Q must be positive semi-definite"), std::string::npos);
  // An unstable mode that Q does not weight: (A, Q^1/2) is not detectable, the
  // doubling iteration's condition (Lin & Xu 2006), and it stays at P = 0, which does not
  // stabilise: refused, with the mode's states named.
  const std::string undetectable = message([&] { discrete_lqr(d, m1(0.0), m1(1.0), {"heel"}); });
  EXPECT_NE(undetectable.find("no stabilising solution"), std::string::npos) << undetectable;
  EXPECT_NE(undetectable.find("states heel"), std::string::npos) << undetectable;
}
