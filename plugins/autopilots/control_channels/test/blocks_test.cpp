// The discrete blocks of control_support/blocks.hpp against their analytic responses:
// the ZOH equivalents exact at the sampling instants, the Tustin ones against their own
// closed-form difference equations and, to O(h^2), against the continuous response.
#include <cmath>

#include <gtest/gtest.h>

#include "blocks.hpp"

using namespace pasim::plugins::control;

namespace {
// The response to a unit step applied at sample 1 (the filter at rest at 0 at sample 0).
std::vector<double> step_response(FirstOrderFilter f, double h, std::size_t n) {
  std::vector<double> y;
  f.start_steady(0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double u = k == 0 ? 0.0 : 1.0;
    y.push_back(f.output(u));
    f.advance(u, h);
  }
  return y;
}
}  // namespace

TEST(Blocks, ZohLagStepIsTheContinuousResponseAtTheSamples) {
  // 1/(T s + 1), input held from t_1: y(t) = 1 - e^{-(t - t_1)/T}, exact at every t_k.
  const double T = 0.8, h = 0.05;
  const FirstOrderFilter lag(FirstOrderSection::lag(T), Discretisation::zoh);
  EXPECT_FALSE(lag.has_feedthrough());
  const auto y = step_response(lag, h, 200);
  for (std::size_t k = 1; k < y.size(); ++k)
    EXPECT_NEAR(y[k], 1.0 - std::exp(-(static_cast<double>(k) - 1.0) * h / T), 1e-12) << k;
}

TEST(Blocks, TustinLagStepFollowsItsDifferenceEquationAndTheContinuousLawToSecondOrder) {
  // (2T + h) y_k = h (u_k + u_{k-1}) + (2T - h) y_{k-1}: for a step at sample 1,
  // y_k = 1 - 2T/(2T + h) r^{k-1}, r = (2T - h)/(2T + h).
  const double T = 0.8;
  double previous_error = 0.0;
  for (const double h : {0.08, 0.04}) {
    const FirstOrderFilter lag(FirstOrderSection::lag(T), Discretisation::tustin);
    EXPECT_TRUE(lag.has_feedthrough());
    const std::size_t n = static_cast<std::size_t>(8.0 / h);
    const auto y = step_response(lag, h, n);
    const double r = (2 * T - h) / (2 * T + h);
    double error = 0.0;
    for (std::size_t k = 1; k < n; ++k) {
      const double kk = static_cast<double>(k);
      EXPECT_NEAR(y[k], 1.0 - 2 * T / (2 * T + h) * std::pow(r, kk - 1.0), 1e-12) << k;
      // Against the continuous step at the midpoint convention of the trapezoid: the
      // input jumps between samples 0 and 1, so the continuous step starts at t_{1/2}.
      error = std::max(error, std::abs(y[k] - (1.0 - std::exp(-(kk - 0.5) * h / T))));
    }
    EXPECT_LT(error, 0.01 * (h / T) * (h / T) * 100.0) << h;
    if (previous_error > 0.0) {
      EXPECT_NEAR(previous_error / error, 4.0, 0.3);  // second order in h
    }
    previous_error = error;
  }
}

TEST(Blocks, TustinLeadLagKeepsItsGainsAtDcAndAtTheNyquistFrequency) {
  // (T1 s + 1)/(T2 s + 1): gain 1 at DC and T1/T2 as s -> infinity, which Tustin maps
  // to z = -1: an input alternating every sample comes out, once the transient has
  // decayed (|r| < 1), with the amplitude T1/T2.
  const double T1 = 0.5, T2 = 0.1, h = 0.02;
  FirstOrderFilter f(FirstOrderSection::lead_lag(T1, T2), Discretisation::tustin);
  f.start_steady(3.0);
  for (int k = 0; k < 50; ++k) {
    EXPECT_NEAR(f.output(3.0), 3.0, 1e-12);  // at rest: DC gain 1
    f.advance(3.0, h);
  }
  double y = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double u = (k % 2 == 0) ? 1.0 : -1.0;
    y = f.output(3.0 + u);
    f.advance(3.0 + u, h);
    if (k > 300) {
      EXPECT_NEAR(y - 3.0, u * T1 / T2, 1e-9) << k;
    }
  }
  // And a step settles to the DC gain.
  for (int k = 0; k < 500; ++k) {
    y = f.output(5.0);
    f.advance(5.0, h);
  }
  EXPECT_NEAR(y, 5.0, 1e-9);
}

TEST(Blocks, ZohLeadLagStepJumpsByTheLeadRatioThenDecaysExactly) {
  // Step response of (T1 s + 1)/(T2 s + 1): 1 - (1 - T1/T2) e^{-t/T2}, exact at the
  // samples under ZOH (direct feedthrough D = T1/T2).
  const double T1 = 0.3, T2 = 1.2, h = 0.1;
  const FirstOrderFilter f(FirstOrderSection::lead_lag(T1, T2), Discretisation::zoh);
  EXPECT_TRUE(f.has_feedthrough());
  const auto y = step_response(f, h, 100);
  EXPECT_NEAR(y[0], 0.0, 1e-15);
  for (std::size_t k = 1; k < y.size(); ++k)
    EXPECT_NEAR(y[k], 1.0 - (1.0 - T1 / T2) * std::exp(-(static_cast<double>(k) - 1.0) * h / T2), 1e-12) << k;
}

TEST(Blocks, WashoutPassesTheStepAndDecaysToZero) {
  // T s/(T s + 1): step response e^{-t/T} (exact under ZOH); zero at DC, so a constant
  // input from the start gives zero and a held step decays to zero.
  const double T = 0.5, h = 0.01;
  const auto zoh = step_response(FirstOrderFilter(FirstOrderSection::washout(T), Discretisation::zoh), h, 2000);
  for (std::size_t k = 1; k < zoh.size(); ++k)
    EXPECT_NEAR(zoh[k], std::exp(-(static_cast<double>(k) - 1.0) * h / T), 1e-12) << k;
  const auto tustin = step_response(FirstOrderFilter(FirstOrderSection::washout(T), Discretisation::tustin), h, 2000);
  EXPECT_NEAR(tustin[1], 2 * T / (2 * T + h), 1e-12);  // the first sample of the jump
  EXPECT_LT(std::abs(tustin.back()), 1e-9);
  FirstOrderFilter w(FirstOrderSection::washout(T), Discretisation::tustin);
  w.start_steady(7.0);
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR(w.output(7.0), 0.0, 1e-12);
    w.advance(7.0, h);
  }
}

TEST(Blocks, IntegratorRampsAndIsClampedWithoutWindup) {
  const double h = 0.1;
  // A constant input 2 from y0 = 1: y_k = 1 + 2 k h under both rules.
  for (const auto method : {Discretisation::zoh, Discretisation::tustin}) {
    FirstOrderFilter f(FirstOrderSection::integrator(), method);
    f.start_at(1.0, 2.0);
    for (int k = 0; k < 50; ++k) {
      EXPECT_NEAR(f.output(2.0), 1.0 + 2.0 * k * h, 1e-12) << k;
      f.advance(2.0, h);
    }
  }
  // The ramp input u = t: the trapezoid is exact (t^2/2), forward Euler (ZOH of the held
  // input) lags by h t / 2.
  FirstOrderFilter tustin(FirstOrderSection::integrator(), Discretisation::tustin);
  FirstOrderFilter zoh(FirstOrderSection::integrator(), Discretisation::zoh);
  EXPECT_FALSE(zoh.has_feedthrough());
  tustin.start_at(0.0, 0.0);
  zoh.start_at(0.0, 0.0);
  for (int k = 0; k < 50; ++k) {
    const double t = k * h;
    EXPECT_NEAR(tustin.output(t), t * t / 2, 1e-12) << k;
    EXPECT_NEAR(zoh.output(t), t * t / 2 - h * t / 2, 1e-12) << k;
    tustin.advance(t, h);
    zoh.advance(t, h);
  }
  // Clamped at 1: held there while the input pushes on, and leaves at once when it turns.
  FirstOrderFilter c(FirstOrderSection::integrator(), Discretisation::zoh);
  c.start_at(0.0, 0.0);
  for (int k = 0; k < 100; ++k) {
    c.advance(1.0, h);
    c.clamp_integrator(-1.0, 1.0);
  }
  EXPECT_NEAR(c.output(0.0), 1.0, 1e-15);
  c.advance(-1.0, h);
  EXPECT_NEAR(c.output(0.0), 0.9, 1e-12);
}

TEST(Blocks, RateLimiterMovesAtItsSlope) {
  // A step of 1 at rate 0.5 /s and h = 0.1 s: 0.05 per period, 20 periods to get there.
  RateLimiter r(0.5);
  EXPECT_DOUBLE_EQ(r.update(0.0, 0.1), 0.0);  // starts at the first input
  for (int k = 1; k <= 25; ++k) EXPECT_NEAR(r.update(1.0, 0.1), std::min(1.0, 0.05 * k), 1e-12) << k;
  // Small changes pass unchanged, and down as up.
  EXPECT_NEAR(r.update(0.97, 0.1), 0.97, 1e-12);
  EXPECT_NEAR(r.update(-1.0, 0.1), 0.92, 1e-12);
}

TEST(Blocks, DeadBandIsZeroInsideAndContinuousOutside) {
  EXPECT_EQ(dead_band(0.0, 2.0), 0.0);
  EXPECT_EQ(dead_band(0.99, 2.0), 0.0);
  EXPECT_EQ(dead_band(-1.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(dead_band(1.5, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(dead_band(-3.0, 2.0), -2.0);
  EXPECT_DOUBLE_EQ(dead_band(0.2, 0.0), 0.2);
}

TEST(Blocks, SwitchHasHysteresis) {
  // Above 10 with a band of 2: on above 11, off below 9, unchanged between.
  Hysteresis s(10.0, 2.0, true);
  EXPECT_FALSE(s.update(9.5));  // first call: 9.5 < 10
  EXPECT_FALSE(s.update(10.9));
  EXPECT_TRUE(s.update(11.1));
  EXPECT_TRUE(s.update(9.1));
  EXPECT_TRUE(s.update(10.0));
  EXPECT_FALSE(s.update(8.9));
  EXPECT_FALSE(s.update(10.5));
  // The first call decides by the threshold alone; `below` is mirrored.
  Hysteresis first(10.0, 2.0, true);
  EXPECT_TRUE(first.update(10.5));
  Hysteresis below(0.0, 1.0, false);
  EXPECT_TRUE(below.update(-0.1));
  EXPECT_TRUE(below.update(0.4));
  EXPECT_FALSE(below.update(0.6));
  EXPECT_FALSE(below.update(-0.4));
  EXPECT_TRUE(below.update(-0.6));
}
