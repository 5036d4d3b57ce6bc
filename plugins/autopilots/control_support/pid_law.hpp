// A discrete PID law for autopilots (thesis 3.5.2: "PID control algorithms ... mainly
// steering devices"; 3.5.6: the heel controller), in the parallel form
//
//   u = offset + P + I + D,  P = kp e,  I = ki * integral of e,
//   D = -kd * (filtered dy/dt)   with e = r - y (wrapped for angles that wrap),
//
// following Astrom & Murray, "Feedback Systems" (Princeton, 2008), chapter 10 (10.4
// integrator windup, 10.5 implementation: filtering the derivative, computer
// implementation) and Astrom & Hagglund, "Advanced PID Control" (ISA, 2006), chapter 3
// (derivative filter, windup protection) and chapter 13 (implementation):
//
// - derivative on the measurement, not the error (no kick on a set-point step), through
//   a first-order filter of time constant T_f = Td / N (Td = kd / kp; N is commonly
//   chosen between 2 and 20), discretised by backward differences (A&M 10.5):
//     D_k = T_f / (T_f + h) D_{k-1} - kd / (T_f + h) (y_k - y_{k-1});
//   a measurement step dy therefore moves D by kd dy / (T_f + h) < kd dy / T_f.
// - the integral by forward differences (A&M 10.5), stored in output units so that a
//   change of ki (gain scheduling) does not bump the output (A&H ch. 13):
//     I_{k+1} = I_k + ki h e_k  [+ (h / T_t) (a_k - v_k)]
//   where v_k is the unsaturated output and a_k what the actuator actually reached.
// - anti-windup (A&M 10.4, A&H ch. 3): `back_calculation` adds the bracket above with
//   the tracking time T_t (default sqrt(Ti Td), or Ti without derivative action: the
//   rule of thumb of A&H ch. 3, Ti = kp / ki, Td = kd / kp); `conditional` (clamping)
//   skips the integration while the output is held back (a_k != v_k) and e_k pushes
//   it further the same way. a_k is the output clamped to the law's limits or, when
//   the caller passes the actuator's value (the adjustment after the host's range and
//   rate limits), that value: windup from the host's limits is then caught as well.
// - bumpless start (A&H ch. 13, bumpless transfer): at the first update the integral
//   is set so that the output equals the actuator's current value (when ki != 0;
//   without integral action the output is offset + P + D).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "measured_quantity.hpp"

namespace pasim::plugins::control {

// Parallel-form gains, SI: kp [u]/[y], ki [u]/([y] s), kd [u] s/[y].
struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
};

enum class AntiWindup { none, conditional, back_calculation };

struct PidSettings {
  double output_min = -std::numeric_limits<double>::infinity();
  double output_max = std::numeric_limits<double>::infinity();
  double offset = 0.0;  // u at zero P + I + D
  AntiWindup anti_windup = AntiWindup::conditional;
  double tracking_time = 0.0;  // s, T_t of back-calculation; 0: the A&H rule from the gains
  // Derivative filter: T_f = filter_time when filter_n == 0, else Td / filter_n.
  double filter_time = 0.0;  // s (0 with filter_n == 0: no filter, D from one backward difference)
  double filter_n = 10.0;
  bool circular = false;  // the measurement is an angle that wraps (heading, TWA): wrap e and dy
};

class PidLaw {
 public:
  PidLaw() = default;
  explicit PidLaw(const PidSettings& settings) : settings_(settings) {}

  const PidSettings& settings() const noexcept { return settings_; }
  PidSettings& settings() noexcept { return settings_; }
  // Forget the past: the next update starts bumplessly again.
  void reset() { started_ = false; }
  bool started() const noexcept { return started_; }

  // T_f for these gains (s).
  double filter_time(const PidGains& g) const {
    if (settings_.filter_n <= 0.0) return settings_.filter_time;
    return g.kp != 0.0 ? std::abs(g.kd / g.kp) / settings_.filter_n : 0.0;
  }
  // T_t for these gains (s); 0 when it cannot be told (no integral or no proportional action).
  double tracking_time(const PidGains& g) const {
    if (settings_.tracking_time > 0.0) return settings_.tracking_time;
    if (g.ki == 0.0 || g.kp == 0.0) return 0.0;
    const double ti = std::abs(g.kp / g.ki), td = std::abs(g.kd / g.kp);
    return td > 0.0 ? std::sqrt(ti * td) : ti;
  }

  // One control period of length h (s): the new output, within [output_min, output_max].
  // `actuator`: the value the actuator holds now (the previous output after any range
  // and rate limits downstream); nullopt when the output is applied as given.
  double update(double setpoint, double measurement, double h, const PidGains& g,
                std::optional<double> actuator = std::nullopt) {
    const double e = settings_.circular ? wrap_angle(setpoint - measurement) : setpoint - measurement;
    if (!started_) {
      started_ = true;
      derivative_ = 0.0;
      // Bumpless: the first output is where the actuator already is.
      integral_ = (g.ki != 0.0 && actuator) ? *actuator - settings_.offset - g.kp * e : 0.0;
    } else {
      const double applied = actuator ? *actuator : std::clamp(last_unsaturated_, settings_.output_min, settings_.output_max);
      const double increment = g.ki * h * last_error_;
      const double held_back = last_unsaturated_ - applied;  // > 0: the actuator stayed below the demand
      const bool saturated = std::abs(held_back) > 1e-9 * (1.0 + std::abs(applied));
      switch (settings_.anti_windup) {
        case AntiWindup::none: integral_ += increment; break;
        case AntiWindup::conditional:
          if (!(saturated && increment * held_back > 0.0)) integral_ += increment;
          break;
        case AntiWindup::back_calculation: {
          integral_ += increment;
          const double tt = tracking_time(g);
          // The tracking term removes the excess at the rate 1/T_t; with h > T_t it
          // would overshoot, so one step removes at most the whole excess.
          if (tt > 0.0) integral_ -= std::min(h / tt, 1.0) * held_back;
          break;
        }
      }
      const double dy = settings_.circular ? wrap_angle(measurement - last_measurement_) : measurement - last_measurement_;
      const double tf = filter_time(g);
      derivative_ = (tf * derivative_ - g.kd * dy) / (tf + h);
    }
    last_error_ = e;
    last_measurement_ = measurement;
    proportional_ = g.kp * e;
    last_unsaturated_ = settings_.offset + proportional_ + integral_ + derivative_;
    return std::clamp(last_unsaturated_, settings_.output_min, settings_.output_max);
  }

  // The terms of the last update (output units), for records and tests.
  double proportional() const noexcept { return proportional_; }
  double integral() const noexcept { return integral_; }
  double derivative() const noexcept { return derivative_; }
  double unsaturated_output() const noexcept { return last_unsaturated_; }

 private:
  PidSettings settings_;
  bool started_ = false;
  double integral_ = 0.0, derivative_ = 0.0, proportional_ = 0.0;
  double last_error_ = 0.0, last_measurement_ = 0.0, last_unsaturated_ = 0.0;
};

}  // namespace pasim::plugins::control
