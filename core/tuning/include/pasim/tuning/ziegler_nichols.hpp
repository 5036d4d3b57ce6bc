// The ultimate-sensitivity method of Ziegler & Nichols ("Optimum settings for
// automatic controllers", Trans. ASME 64, 1942, pp. 759-768): the proportional gain Ku
// at which the loop under P control alone oscillates without decay, and the period Tu
// of that oscillation, give the PID gains (Astrom & Hagglund, "PID Controllers:
// Theory, Design, and Tuning", 2nd ed., ISA 1995, section 4.3, table 4.2)
//   Kp = 0.6 Ku, Ti = Tu / 2, Td = Tu / 8,  i.e.  ki = Kp/Ti = 1.2 Ku/Tu, kd = Kp Td = 0.075 Ku Tu.
// The thesis estimated Ku = 0.25 and Tu = 7 s for the Moth's heel with a 0.1 deg
// set-point step and used Pessen's integral rule (3.5.6, its ref. [134]), tabulated
// as Kp = 0.7 Ku, Ti = 0.4 Tu, Td = 0.15 Tu.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace pasim::tuning {

// The oscillation of e(t) over t >= window_start, about its mean there: zero
// crossings (linearly interpolated) cut it into half-cycles, each with its largest
// deviation A_i; a least-squares line through (t_i, ln A_i) gives the envelope's
// growth rate sigma, so the amplitude ratio over one period is exp(sigma Tu).
struct Oscillation {
  int half_cycles = 0;
  double period = 0.0;            // s, twice the mean half-cycle
  double ratio_per_period = 0.0;  // envelope growth over one period (1: sustained)
  double amplitude = 0.0;         // of the last half-cycle
  bool oscillating = false;       // at least 4 half-cycles above the amplitude floor
};

Oscillation analyse_oscillation(std::span<const double> time, std::span<const double> error, double window_start,
                                double amplitude_floor);

// One run under P control.
struct ProportionalRun {
  bool completed = true;  // false: the run stopped (capsize, divergence): unstable
  std::vector<double> time, error;
};

struct UltimateGainSettings {
  double kp_min = 0.0, kp_max = 1.0;  // the gains searched (> 0)
  int grid = 8;                       // log-spaced gains tried from kp_min upwards
  int bisections = 8;                 // then halvings (geometric) of the stable/unstable bracket
  double window_fraction = 0.5;       // the last half of the run (after window_from) is analysed
  double window_from = 0.0;           // s: e.g. the set-point step
  // Sustained: the envelope keeps at least this fraction of its amplitude over a
  // period (an oscillation that decays more slowly than this counts as undamped; on
  // 1/(s+1)^3 this alone puts Ku 1.7 % low, tests/tuning/ziegler_nichols_test.cpp).
  double sustained_ratio = 0.98;
  double relative_floor = 1e-3;  // amplitudes below this fraction of max |e| are noise
};

struct SweepPoint {
  double kp = 0.0;
  bool completed = true;
  Oscillation oscillation;
  bool unstable = false;  // stopped, or a sustained or growing oscillation
};

struct UltimateGain {
  bool found = false;
  double ku = 0.0, tu = 0.0;
  std::vector<SweepPoint> runs;  // in the order run
  std::string message;
};

// The smallest kp above the first stable one at which the loop oscillates without
// decay (or stops), between kp_min and kp_max. For an open-loop unstable plant (the
// Moth in roll) the low gains stop too: the search starts above the first stable one.
UltimateGain find_ultimate_gain(const std::function<ProportionalRun(double kp)>& run, const UltimateGainSettings& settings);

struct PidRule {
  double kp = 0.0, ki = 0.0, kd = 0.0;
};
PidRule ziegler_nichols_pid(double ku, double tu);   // classic: 0.6 Ku, 1.2 Ku/Tu, 0.075 Ku Tu
PidRule pessen_integral_rule(double ku, double tu);  // 0.7 Ku, 1.75 Ku/Tu, 0.105 Ku Tu

}  // namespace pasim::tuning
