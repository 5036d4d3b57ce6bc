// The tuning cost (core/tuning/cost.hpp): the integrals against closed forms, the
// clipping, and the capsize penalty's two properties: every stopped run behind every
// completed one, and a stopped run that lasted longer never worse.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pasim/tuning/cost.hpp"

using namespace pasim::tuning;

namespace {
struct Signal {
  std::vector<double> t, e;
};
Signal sample(double duration, double dt, double (*f)(double)) {
  Signal s;
  for (int i = 0; i * dt <= duration + 1e-12; ++i) {
    s.t.push_back(i * dt);
    s.e.push_back(f(i * dt));
  }
  return s;
}
}  // namespace

TEST(TuningCost, IntegralsOfKnownErrors) {
  // A ramp e = -t over 2 s: IAE = 2 (the trapezoid is exact on a line), ISE = 8/3.
  const Signal ramp = sample(2.0, 0.001, [](double t) { return -t; });
  EXPECT_NEAR(tracking_cost(ramp.t, ramp.e, ErrorNorm::absolute, 2.0, std::nullopt, 10.0).integral, 2.0, 1e-12);
  EXPECT_NEAR(tracking_cost(ramp.t, ramp.e, ErrorNorm::squared, 2.0, std::nullopt, 10.0).integral, 8.0 / 3.0, 1e-6);
  // A decaying error e = exp(-t / tau): IAE -> tau, ISE -> tau / 2 (first-order loop).
  const Signal decay = sample(20.0, 0.001, [](double t) { return std::exp(-t / 2.0); });
  EXPECT_NEAR(tracking_cost(decay.t, decay.e, ErrorNorm::absolute, 20.0, std::nullopt, 10.0).total(), 2.0, 1e-4);
  EXPECT_NEAR(tracking_cost(decay.t, decay.e, ErrorNorm::squared, 20.0, std::nullopt, 10.0).total(), 1.0, 1e-4);
  EXPECT_EQ(tracking_cost(decay.t, decay.e, ErrorNorm::absolute, 20.0, std::nullopt, 10.0).penalty, 0.0);
}

TEST(TuningCost, ErrorsAreClippedToThePenaltyError) {
  // |e| = 5 with E = 2: charged as 2 per second.
  const Signal big = sample(3.0, 0.5, [](double) { return 5.0; });
  EXPECT_DOUBLE_EQ(tracking_cost(big.t, big.e, ErrorNorm::absolute, 3.0, std::nullopt, 2.0).integral, 6.0);
  EXPECT_DOUBLE_EQ(tracking_cost(big.t, big.e, ErrorNorm::squared, 3.0, std::nullopt, 2.0).integral, 12.0);
  // A non-finite error (a diverged state) counts as E.
  const std::vector<double> t{0.0, 1.0}, e{0.0, NAN};
  EXPECT_DOUBLE_EQ(tracking_cost(t, e, ErrorNorm::absolute, 1.0, std::nullopt, 2.0).integral, 1.0);
}

TEST(TuningCost, AStoppedRunRanksBehindEveryCompletedRun) {
  // T = 10 s, E = 4. The worst completed run: |e| = E throughout, E T = 40. A run that
  // capsized after 9.99 s with no error at all still costs E T + E * 0.01.
  const double T = 10.0, E = 4.0;
  const Signal worst = sample(T, 0.01, [](double) { return 4.0; });
  const double worst_completed = tracking_cost(worst.t, worst.e, ErrorNorm::absolute, T, std::nullopt, E).total();
  EXPECT_NEAR(worst_completed, E * T, 1e-9);
  const Signal calm = sample(9.99, 0.01, [](double) { return 0.0; });
  const CostBreakdown late = tracking_cost(calm.t, calm.e, ErrorNorm::absolute, T, 9.99, E);
  EXPECT_NEAR(late.penalty, E * T + E * 0.01, 1e-9);
  EXPECT_GT(late.total(), worst_completed);
  // The same for ISE: E^2 per second.
  EXPECT_GT(tracking_cost(calm.t, calm.e, ErrorNorm::squared, T, 9.99, E).total(),
            tracking_cost(worst.t, worst.e, ErrorNorm::squared, T, std::nullopt, E).total());
}

TEST(TuningCost, AStoppedRunThatLastedLongerNeverCostsMore) {
  // The same growing error (a capsize in the making) stopped at 2, 4, 6 and 8 s: the
  // cost falls as the survival time grows, for both norms (dJ/dt_s = |e|^p - E^p <= 0).
  const double T = 10.0, E = 45.0;
  const Signal roll = sample(T, 0.01, [](double t) { return 2.0 * std::exp(0.35 * t); });  // 2 deg to 66 deg
  for (const ErrorNorm norm : {ErrorNorm::absolute, ErrorNorm::squared}) {
    double previous = INFINITY;
    for (double stop : {2.0, 4.0, 6.0, 8.0}) {
      const auto n = static_cast<std::size_t>(std::lround(stop / 0.01)) + 1;
      const double j = tracking_cost(std::span(roll.t).first(n), std::span(roll.e).first(n), norm, T, stop, E).total();
      EXPECT_LT(j, previous) << norm_name(norm) << " stop at " << stop;
      previous = j;
    }
  }
}
