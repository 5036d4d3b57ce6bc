// The PID law against analytic closed-loop responses on a first-order plant
// T x' = -x + K u (static gain K, time constant T), sampled with a zero-order hold.
#include <complex>
#include <functional>

#include <gtest/gtest.h>

#include "pid_law.hpp"

using namespace pasim;
using namespace pasim::plugins::control;

namespace {
struct FirstOrderPlant {
  double gain = 1.0, time_constant = 1.0, x = 0.0;
  // Exact over one hold of u for h.
  void advance(double u, double h) {
    const double a = std::exp(-h / time_constant);
    x = a * x + gain * (1.0 - a) * u;
  }
};

struct Response {
  std::vector<double> t, x, u;
  double at(double time) const {
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= time - 1e-12) return x[i];
    return x.back();
  }
};

// Closed loop over `duration` with set-point r(t); `actuator` limits what the plant
// receives (the host's range and rate) and is fed back to the law.
Response closed_loop(PidLaw& law, const PidGains& g, FirstOrderPlant plant, double h, double duration,
                     const std::function<double(double)>& r,
                     const std::function<double(double, double)>& actuator = nullptr) {
  Response out;
  double applied = 0.0;
  const auto steps = static_cast<int>(std::lround(duration / h));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * h;
    out.t.push_back(t);
    out.x.push_back(plant.x);
    const double u = law.update(r(t), plant.x, h, g, actuator ? std::optional<double>(applied) : std::nullopt);
    applied = actuator ? actuator(u, applied) : u;
    out.u.push_back(applied);
    plant.advance(applied, h);
  }
  return out;
}

double overshoot(const Response& r, double final_value) {
  double peak = 0.0;
  for (double x : r.x) peak = std::max(peak, x);
  return (peak - final_value) / final_value;
}

// 2 % settling time: the last time the response is outside the band.
double settling_time(const Response& r, double final_value) {
  double last = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (std::abs(r.x[i] - final_value) > 0.02 * std::abs(final_value)) last = r.t[i];
  return last;
}

PidSettings plain() {
  PidSettings s;
  s.anti_windup = AntiWindup::none;
  return s;
}
}  // namespace

TEST(PidLaw, ProportionalControlLeavesTheSteadyErrorOneOverOnePlusLoopGain) {
  // u = kp e on K / (T s + 1): x_ss = K kp / (1 + K kp) r, closed-loop time constant
  // T / (1 + K kp) (Astrom & Murray 2008, ch. 10.1: proportional control leaves an error).
  const double K = 2.0, T = 1.0, kp = 3.0, h = 1e-3;
  PidLaw law(plain());
  const Response r = closed_loop(law, {kp, 0, 0}, {K, T}, h, 3.0, [](double) { return 1.0; });
  const double error = 1.0 - r.x.back(), expected = 1.0 / (1.0 + K * kp);
  EXPECT_NEAR(error, expected, 1e-6);
  const double tau = T / (1.0 + K * kp), x_ss = 1.0 - expected;
  // The hold delays the loop by about h/2: 1 % on x(tau).
  EXPECT_NEAR(r.at(tau) / x_ss, 1.0 - std::exp(-1.0), 0.01);
  EXPECT_NEAR(overshoot(r, x_ss), 0.0, 1e-9);
  EXPECT_NEAR(settling_time(r, x_ss), tau * std::log(50.0), 0.02 * tau + h);
  std::printf("P: steady error %.6f (1/(1+K kp) = %.6f), overshoot %.2g, 2%% settling %.4f s (analytic %.4f s)\n",
              error, expected, overshoot(r, x_ss), settling_time(r, x_ss), tau * std::log(50.0));
}

TEST(PidLaw, IntegralActionRemovesTheSteadyErrorWithTheExpectedTimeConstant) {
  // PI with Ti = T cancels the plant pole: L = K kp / (T s), a first-order closed loop
  // of time constant T / (K kp) and no steady error.
  const double K = 2.0, T = 1.0, kp = 3.0, h = 1e-3;
  PidLaw law(plain());
  const Response r = closed_loop(law, {kp, kp / T, 0}, {K, T}, h, 3.0, [](double) { return 1.0; });
  const double tau = T / (K * kp);
  EXPECT_NEAR(r.x.back(), 1.0, 1e-4);  // the hold's half-step delay leaves a 1e-5 overshoot
  EXPECT_NEAR(r.at(tau), 1.0 - std::exp(-1.0), 0.01);
  EXPECT_NEAR(r.at(3 * tau), 1.0 - std::exp(-3.0), 0.01);
  EXPECT_LT(overshoot(r, 1.0), 1e-3);
  std::printf("PI (Ti = T): steady error %.2e, overshoot %.2g, 2%% settling %.4f s (analytic %.4f s)\n",
              1.0 - r.x.back(), overshoot(r, 1.0), settling_time(r, 1.0), tau * std::log(50.0));
}

TEST(PidLaw, UnderdampedPiStepMatchesTheAnalyticOvershoot) {
  // PI with Ti < T: closed loop K kp (Ti s + 1) / (T Ti s^2 + Ti (1 + K kp) s + K kp).
  // Its step response is 1 + sum over the poles p of N(p) / (p D'(p)) e^(p t).
  const double K = 1.0, T = 1.0, kp = 2.0, ti = 0.25, h = 1e-3;
  const double a2 = T * ti, a1 = ti * (1 + K * kp), a0 = K * kp;
  using C = std::complex<double>;
  const C disc = std::sqrt(C(a1 * a1 - 4 * a2 * a0));
  const C p1 = (-a1 + disc) / (2 * a2), p2 = (-a1 - disc) / (2 * a2);
  const auto analytic = [&](double t) {
    C y = 1.0;
    for (const C& p : {p1, p2}) y += K * kp * (ti * p + 1.0) / (p * (2 * a2 * p + a1)) * std::exp(p * t);
    return y.real();
  };
  double peak = 0.0, settle = 0.0;
  for (double t = 0; t < 5; t += h) {
    peak = std::max(peak, analytic(t));
    if (std::abs(analytic(t) - 1.0) > 0.02) settle = t;
  }
  PidLaw law(plain());
  const Response r = closed_loop(law, {kp, kp / ti, 0}, {K, T}, h, 10.0, [](double) { return 1.0; });
  for (double t : {0.2, 0.5, 1.0, 2.0}) EXPECT_NEAR(r.at(t), analytic(t), 0.01) << t;
  EXPECT_NEAR(overshoot(r, 1.0), peak - 1.0, 0.01);
  EXPECT_NEAR(settling_time(r, 1.0), settle, 0.05);
  EXPECT_NEAR(r.x.back(), 1.0, 1e-5);  // the poles decay as exp(-1.5 t)
  std::printf("PI (Ti = T/4): overshoot %.4f (analytic %.4f), 2%% settling %.3f s (analytic %.3f s), steady error %.1e\n",
              overshoot(r, 1.0), peak - 1.0, settling_time(r, 1.0), settle, 1.0 - r.x.back());
}

TEST(PidLaw, AntiWindupBoundsTheRecoveryFromSaturation) {
  // The set-point asks for x = 1.5 for 10 s but u is limited to [-1, 1] (x <= 1); then
  // it drops to 0.5. Without protection the integral grows by ki * 0.5 per second of
  // saturation and the output stays pinned long after; with clamping or back-calculation
  // the loop recovers like an unsaturated one.
  const double K = 1.0, T = 1.0, kp = 2.0, ki = 4.0, h = 1e-3;
  const auto r = [](double t) { return t < 10.0 ? 1.5 : 0.5; };
  const auto recovery = [&](AntiWindup mode, bool host_limits, bool saturating = true) {
    PidSettings s;
    s.anti_windup = mode;
    std::function<double(double, double)> actuator;
    if (host_limits) {
      // The host clamps to the range, then to 2 /s (the law has no limits of its own).
      actuator = [h](double u, double before) { return std::clamp(std::clamp(u, -1.0, 1.0), before - 2 * h, before + 2 * h); };
    } else if (saturating) {
      s.output_min = -1.0;
      s.output_max = 1.0;
    }
    PidLaw law(s);
    // The reference: the same 0.5 drop from x = 1 without any limit.
    const auto r_free = [](double t) { return t < 10.0 ? 1.0 : 0.5; };
    const Response out = closed_loop(law, {kp, ki, 0}, {K, T}, h, 30.0,
                                     saturating ? std::function<double(double)>(r) : r_free, actuator);
    double last_outside = 10.0;
    for (std::size_t i = 0; i < out.t.size(); ++i)
      if (out.t[i] > 10.0 && std::abs(out.x[i] - 0.5) > 0.02) last_outside = out.t[i];
    return last_outside - 10.0;
  };
  const double free = recovery(AntiWindup::none, false, false);
  const double none = recovery(AntiWindup::none, false);
  const double clamped = recovery(AntiWindup::conditional, false);
  const double tracked = recovery(AntiWindup::back_calculation, false);
  const double clamped_host = recovery(AntiWindup::conditional, true);
  const double tracked_host = recovery(AntiWindup::back_calculation, true);
  std::printf("recovery to 2 %% after 10 s of saturation: none %.2f s, conditional %.2f s, back-calculation %.2f s; "
              "host limits: conditional %.2f s, back-calculation %.2f s; unsaturated loop %.2f s\n",
              none, clamped, tracked, clamped_host, tracked_host, free);
  EXPECT_GT(none, free + 5.0);  // wound up: ki * 0.5 * 10 s = 20 of integral to unwind at ~2 /s
  // Protected, the loop recovers about as fast as one that never saturated.
  for (double t : {clamped, tracked, clamped_host, tracked_host}) EXPECT_LT(t, free + 1.0);
}

TEST(PidLaw, DerivativeOnTheMeasurementIsFilteredAndHasNoSetPointKick) {
  const double kd = 2.0, h = 0.01, tf = 0.1;
  PidSettings s = plain();
  s.filter_n = 0.0;
  s.filter_time = tf;
  PidLaw law(s);
  const PidGains g{0.0, 0.0, kd};
  EXPECT_DOUBLE_EQ(law.update(0.0, 0.0, h, g), 0.0);
  // A unit measurement step: D jumps by kd / (T_f + h), below the bound kd / T_f, then
  // decays by T_f / (T_f + h) per step (the filter's pole).
  const double first = law.update(0.0, 1.0, h, g);
  EXPECT_NEAR(first, -kd / (tf + h), 1e-12);
  EXPECT_LT(std::abs(first), kd / tf);
  double previous = first;
  for (int k = 0; k < 50; ++k) {
    const double d = law.update(0.0, 1.0, h, g);
    EXPECT_NEAR(d, previous * tf / (tf + h), 1e-12);
    previous = d;
  }
  // After 0.5 s = 5 T_f the kick is almost gone (e^-5 with backward differences' lag).
  EXPECT_LT(std::abs(previous), 0.01 * std::abs(first));
  // A set-point step does not move D at all (derivative on the measurement).
  EXPECT_NEAR(law.update(5.0, 1.0, h, g), previous * tf / (tf + h), 1e-12);
  // Unfiltered, the same step gives kd / h: 10 times the filtered peak here.
  PidSettings raw = plain();
  raw.filter_n = 0.0;
  raw.filter_time = 0.0;
  PidLaw unfiltered(raw);
  unfiltered.update(0.0, 0.0, h, g);
  EXPECT_NEAR(unfiltered.update(0.0, 1.0, h, g), -kd / h, 1e-9);
  // With N: T_f = Td / N = kd / (kp N).
  PidLaw with_n(plain());
  EXPECT_NEAR(with_n.filter_time({2.0, 0.0, 0.5}), 0.5 / 2.0 / 10.0, 1e-15);
}

TEST(PidLaw, StartsBumplesslyAndWrapsAngles) {
  PidSettings s = plain();
  s.offset = 0.3;
  PidLaw law(s);
  // ki != 0: the first output is the actuator's value whatever the error.
  EXPECT_NEAR(law.update(1.0, 0.0, 0.1, {2.0, 1.0, 0.0}, 0.7), 0.7, 1e-15);
  EXPECT_NEAR(law.integral(), 0.7 - 0.3 - 2.0, 1e-15);
  // ki == 0: offset + P.
  PidLaw p_only(s);
  EXPECT_NEAR(p_only.update(1.0, 0.0, 0.1, {2.0, 0.0, 0.0}, 0.7), 2.3, 1e-15);
  // Heading: from 010 to 350 is 20 deg to port, not 340 to starboard; the derivative
  // of a heading crossing north is small.
  PidSettings c = plain();
  c.circular = true;
  c.filter_n = 0.0;
  PidLaw heading(c);
  const double deg = units::deg;
  EXPECT_NEAR(heading.update(350 * deg, 10 * deg, 0.1, {1.0, 0.0, 0.0}), -20 * deg, 1e-12);
  heading.update(350 * deg, 359 * deg, 0.1, {1.0, 0.0, 1.0});
  EXPECT_NEAR(heading.update(350 * deg, 1 * deg, 0.1, {1.0, 0.0, 1.0}), -11 * deg - 2 * deg / 0.1, 1e-9);
}
