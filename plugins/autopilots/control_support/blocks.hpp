// Discrete-time building blocks of control laws (the components of a flight-control
// channel in the manner of JSBSim's <channel>s: filters, integrator, limiters, dead
// band, a switch with hysteresis), independent of any configuration. One call per
// control period h; all values SI.
//
// First-order sections H(s) = (b1 s + b0) / (a1 s + a0), a1 > 0, cover the lag
// 1/(T s + 1), the lead-lag (T1 s + 1)/(T2 s + 1), the washout T s/(T s + 1) and the
// integrator 1/s. Two discretisations (Astrom & Wittenmark, "Computer-Controlled
// Systems", 3rd ed. 1997, ch. 2 "sampling of continuous-time systems" and ch. 8
// "approximating continuous-time controllers"; Franklin, Powell & Workman, "Digital
// Control of Dynamic Systems", 3rd ed. 1998, ch. 6 "discrete equivalents"):
//
// - Tustin (bilinear, trapezoidal integration), s <- (2/h)(z - 1)/(z + 1), with c = 2/h:
//     (a1 c + a0) y_k = (b1 c + b0) u_k + (b0 - b1 c) u_{k-1} - (a0 - a1 c) y_{k-1}.
//   It keeps the DC gain (z = 1: b0/a0) and maps s = infinity to the Nyquist frequency
//   (z = -1: b1/a1), and has a direct feedthrough (y_k depends on u_k).
// - zero-order hold, exact for an input held over the step (as the host holds a
//   demand): in the state-space form x' = -p x + u, y = g x + D u with p = a0/a1,
//   D = b1/a1, g = b0/a1 - b1 a0/a1^2,
//     x_{k+1} = e^{-p h} x_k + (1 - e^{-p h})/p u_k     (h when p = 0),  y_k = g x_k + D u_k,
//   the Phi = e^{Ah}, Gamma = int_0^h e^{As} ds B of A&W ch. 2. Its step response equals
//   the continuous one at the sampling instants; without D (lag, integrator: forward
//   Euler) the output does not depend on the current input, so such a block can close
//   a loop in a graph of blocks.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace pasim::plugins::control {

enum class Discretisation { tustin, zoh };

// H(s) = (b1 s + b0) / (a1 s + a0).
struct FirstOrderSection {
  double b1 = 0.0, b0 = 1.0, a1 = 1.0, a0 = 1.0;

  static FirstOrderSection lag(double time_constant) { return {0.0, 1.0, time_constant, 1.0}; }
  static FirstOrderSection lead_lag(double lead_time, double lag_time) { return {lead_time, 1.0, lag_time, 1.0}; }
  static FirstOrderSection washout(double time_constant) { return {time_constant, 0.0, time_constant, 1.0}; }
  static FirstOrderSection integrator() { return {0.0, 1.0, 1.0, 0.0}; }

  bool is_integrator() const noexcept { return a0 == 0.0; }
  double dc_gain() const noexcept { return b0 / a0; }
  double high_frequency_gain() const noexcept { return b1 / a1; }
};

class FirstOrderFilter {
 public:
  FirstOrderFilter() = default;
  FirstOrderFilter(const FirstOrderSection& section, Discretisation method) : s_(section), method_(method) {}

  const FirstOrderSection& section() const noexcept { return s_; }
  Discretisation method() const noexcept { return method_; }
  // Whether y_k depends on u_k (Tustin always; ZOH when b1 != 0).
  bool has_feedthrough() const noexcept { return method_ == Discretisation::tustin || s_.b1 != 0.0; }

  // At rest at the constant input u: y = H(0) u (not for an integrator).
  void start_steady(double u) { start_at(s_.dc_gain() * u, u); }
  // The first output is y when the first input is u.
  void start_at(double y, double u) {
    if (method_ == Discretisation::tustin) {
      first_ = true;
      y_prev_ = y;
      u_prev_ = u;
    } else {
      const double d = s_.b1 / s_.a1, g = s_.b0 / s_.a1 - s_.b1 * s_.a0 / (s_.a1 * s_.a1);
      x_ = g != 0.0 ? (y - d * u) / g : 0.0;
    }
  }

  // y_k for the input u_k.
  double output(double u) const {
    if (method_ == Discretisation::zoh) {
      const double d = s_.b1 / s_.a1, g = s_.b0 / s_.a1 - s_.b1 * s_.a0 / (s_.a1 * s_.a1);
      return g * x_ + d * u;
    }
    if (first_) return y_prev_;
    const double c = 2.0 / h_prev_;
    return ((s_.b1 * c + s_.b0) * u + (s_.b0 - s_.b1 * c) * u_prev_ - (s_.a0 - s_.a1 * c) * y_prev_) /
           (s_.a1 * c + s_.a0);
  }

  // Accepts u_k and moves to the next sample, h later.
  void advance(double u, double h) {
    if (method_ == Discretisation::zoh) {
      const double p = s_.a0 / s_.a1;
      // (1 - e^{-p h}) / p, by expm1 so that it tends to h as p -> 0.
      const double gamma = p != 0.0 ? -std::expm1(-p * h) / p : h;
      x_ = std::exp(-p * h) * x_ + gamma * u;
    } else {
      y_prev_ = output(u);
      u_prev_ = u;
      h_prev_ = h;
      first_ = false;
    }
  }
  // An integrator's output held within [lo, hi] after advance(): clamping its state,
  // the simplest anti-windup (Astrom & Murray, "Feedback Systems", 2008, 10.4). For an
  // integrator section (y = x under ZOH, y_{k-1} under Tustin) only.
  void clamp_integrator(double lo, double hi) {
    if (method_ == Discretisation::zoh)
      x_ = std::clamp(x_, lo, hi);
    else
      y_prev_ = std::clamp(y_prev_, lo, hi);
  }

 private:
  FirstOrderSection s_;
  Discretisation method_ = Discretisation::tustin;
  double x_ = 0.0;                                      // ZOH state
  double u_prev_ = 0.0, y_prev_ = 0.0, h_prev_ = 1.0;  // Tustin memory
  bool first_ = true;
};

// The output moves towards the input by at most `rate` h per period (rate > 0); it
// starts at the first input, or where it is told.
class RateLimiter {
 public:
  RateLimiter() = default;
  explicit RateLimiter(double rate) : rate_(rate) {}
  void reset() { started_ = false; }
  // Starts from y instead of the first input (an adjustment's current value).
  void start_at(double y) {
    started_ = true;
    y_ = y;
  }
  // y_k for u_k, at most rate h from y_{k-1} (h ignored at the first call without start_at).
  double update(double u, double h) {
    if (!started_) {
      started_ = true;
      y_ = u;
    } else {
      const double step = rate_ * h;
      y_ += std::clamp(u - y_, -step, step);
    }
    return y_;
  }
  double output() const noexcept { return y_; }

 private:
  double rate_ = std::numeric_limits<double>::infinity();
  double y_ = 0.0;
  bool started_ = false;
};

// Zero within +-width/2 of zero, the input less width/2 towards zero outside: continuous,
// slope 1 beyond the band (the "dead zone" nonlinearity, Slotine & Li, "Applied Nonlinear
// Control", 1991, 5.1).
inline double dead_band(double u, double width) {
  const double half = 0.5 * width;
  return u > half ? u - half : u < -half ? u + half : 0.0;
}

// A comparison of x with a threshold with hysteresis (a Schmitt trigger): with `above`,
// it turns on when x > threshold + band/2 and off when x < threshold - band/2 and keeps
// its state in between (`below`: mirrored). The first call decides by x > threshold
// (x < threshold).
class Hysteresis {
 public:
  Hysteresis() = default;
  Hysteresis(double threshold, double band, bool above) : threshold_(threshold), band_(band), above_(above) {}
  void reset() { started_ = false; }
  bool update(double x) {
    const double s = above_ ? x - threshold_ : threshold_ - x;  // > 0: on the "on" side
    if (!started_) {
      started_ = true;
      on_ = s > 0.0;
    } else if (s > 0.5 * band_) {
      on_ = true;
    } else if (s < -0.5 * band_) {
      on_ = false;
    }
    return on_;
  }
  bool on() const noexcept { return on_; }

 private:
  double threshold_ = 0.0, band_ = 0.0;
  bool above_ = true, started_ = false, on_ = false;
};

}  // namespace pasim::plugins::control
