// The Ziegler-Nichols ultimate-gain search (core/tuning/ziegler_nichols.hpp): the
// envelope analysis on synthetic oscillations of known growth and period, and the
// whole search on a loop whose ultimate gain is analytic, P control of
// G(s) = 1 / (s + 1)^3 (integrated here), where 1 + Ku G(j w) = 0 gives w_u = sqrt(3)
// rad/s (the phase of G is -180 deg) and Ku = |1 / G(j w_u)| = (1 + 3)^(3/2) = 8,
// Tu = 2 pi / sqrt(3) = 3.628 s (Astrom & Hagglund 1995, section 4.3).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "pasim/tuning/ziegler_nichols.hpp"

using namespace pasim::tuning;

namespace {
constexpr double pi = 3.14159265358979323846;

struct Signal {
  std::vector<double> t, e;
};
Signal damped_sine(double sigma, double period, double offset, double duration) {
  Signal s;
  for (double t = 0.0; t <= duration; t += 0.01) {
    s.t.push_back(t);
    s.e.push_back(offset + std::exp(sigma * t) * std::sin(2.0 * pi * t / period + 0.3));
  }
  return s;
}

// P control of 1 / (s + 1)^3 after a unit set-point step at t = 0 (RK4, 0.01 s).
ProportionalRun third_order_loop(double kp) {
  ProportionalRun r;
  std::array<double, 3> x{};  // the three lags; y = x[2]
  const auto f = [&](const std::array<double, 3>& s) {
    const double u = kp * (1.0 - s[2]);
    return std::array<double, 3>{u - s[0], s[0] - s[1], s[1] - s[2]};
  };
  const double dt = 0.01;
  for (int i = 0; i <= 6000; ++i) {
    r.time.push_back(i * dt);
    r.error.push_back(1.0 - x[2]);
    if (std::abs(x[2]) > 1e3) {  // "capsized"
      r.completed = false;
      break;
    }
    const auto add = [](const std::array<double, 3>& a, const std::array<double, 3>& b, double h) {
      return std::array<double, 3>{a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2]};
    };
    const auto k1 = f(x), k2 = f(add(x, k1, dt / 2)), k3 = f(add(x, k2, dt / 2)), k4 = f(add(x, k3, dt));
    for (int j = 0; j < 3; ++j) x[j] += dt / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return r;
}
}  // namespace

TEST(ZieglerNichols, EnvelopeOfKnownOscillations) {
  // Growth over a period exp(sigma P): decaying, sustained and growing, about an offset
  // (P control leaves a steady error).
  for (const double sigma : {-0.05, 0.0, 0.04}) {
    const Signal s = damped_sine(sigma, 2.5, 0.7, 40.0);
    const Oscillation o = analyse_oscillation(s.t, s.e, 20.0, 1e-3);
    EXPECT_TRUE(o.oscillating) << sigma;
    EXPECT_NEAR(o.period, 2.5, 0.02) << sigma;
    EXPECT_NEAR(o.ratio_per_period, std::exp(sigma * 2.5), 0.03) << sigma;
    // 20 s of a 2.5 s period: 16 half-cycles, less the part ones at the window's ends
    // and the one the hysteresis band may take from a small first or last swing.
    EXPECT_GE(o.half_cycles, 13);
    EXPECT_LE(o.half_cycles, 16);
  }
}

TEST(ZieglerNichols, ASettledOrMonotoneSignalIsNotAnOscillation) {
  // Decayed into the noise floor before the window ends: not an oscillation.
  const Signal fast = damped_sine(-1.0, 2.0, 0.0, 40.0);
  EXPECT_FALSE(analyse_oscillation(fast.t, fast.e, 5.0, 1e-3).oscillating);
  // A first-order approach to the set-point: no crossing at all.
  std::vector<double> t, e;
  for (double x = 0.0; x < 20.0; x += 0.01) {
    t.push_back(x);
    e.push_back(std::exp(-x / 3.0));
  }
  const Oscillation o = analyse_oscillation(t, e, 10.0, 1e-6);
  EXPECT_FALSE(o.oscillating);
  EXPECT_LT(o.half_cycles, 4);
}

TEST(ZieglerNichols, UltimateGainOfAThirdOrderLag) {
  UltimateGainSettings s;
  s.kp_min = 0.5;
  s.kp_max = 50.0;
  const UltimateGain u = find_ultimate_gain(third_order_loop, s);
  ASSERT_TRUE(u.found) << u.message;
  std::printf("1/(s+1)^3: Ku %.4f (analytic 8), Tu %.4f s (analytic %.4f s), %zu runs\n", u.ku, u.tu,
              2 * pi / std::sqrt(3.0), u.runs.size());
  // The search takes as sustained a loop that keeps 98 % of its amplitude per period:
  // that loop's gain is analytic too, sigma = -1 + k^(1/3)/2 = ln(0.98)/Tu: k = 7.867.
  EXPECT_NEAR(u.ku, 8.0, 0.03 * 8.0);
  EXPECT_GT(u.ku, 7.8);
  EXPECT_NEAR(u.tu, 2 * pi / std::sqrt(3.0), 0.02 * 3.628);
  // Below Ku the runs settle or decay, above it they oscillate or stop.
  for (const auto& p : u.runs) EXPECT_EQ(p.unstable, p.kp >= u.ku) << p.kp;
  // The classic rule (Ziegler & Nichols 1942; Astrom & Hagglund 1995, table 4.2).
  const PidRule zn = ziegler_nichols_pid(8.0, 4.0);
  EXPECT_DOUBLE_EQ(zn.kp, 4.8);
  EXPECT_DOUBLE_EQ(zn.ki, 2.4);   // Kp / (Tu / 2)
  EXPECT_DOUBLE_EQ(zn.kd, 2.4);   // Kp Tu / 8
  const PidRule pessen = pessen_integral_rule(8.0, 4.0);
  EXPECT_DOUBLE_EQ(pessen.kp, 5.6);
  EXPECT_DOUBLE_EQ(pessen.ki, 3.5);   // Kp / (0.4 Tu)
  EXPECT_NEAR(pessen.kd, 3.36, 1e-12);  // Kp 0.15 Tu
}

TEST(ZieglerNichols, NoBracketIsReportedNotGuessed) {
  // Never unstable below kp_max (1/(s+1)^3 needs 8), and never stable (all stop).
  UltimateGainSettings s;
  s.kp_min = 0.1;
  s.kp_max = 4.0;
  s.grid = 4;
  const UltimateGain low = find_ultimate_gain(third_order_loop, s);
  EXPECT_FALSE(low.found);
  EXPECT_NE(low.message.find("no sustained oscillation up to kp = 4"), std::string::npos) << low.message;
  const UltimateGain never = find_ultimate_gain([](double) { return ProportionalRun{false, {0.0, 0.1}, {1.0, 2.0}}; }, s);
  EXPECT_FALSE(never.found);
  EXPECT_NE(never.message.find("every gain"), std::string::npos) << never.message;
}
