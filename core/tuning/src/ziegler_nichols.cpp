#include "pasim/tuning/ziegler_nichols.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

namespace pasim::tuning {

Oscillation analyse_oscillation(std::span<const double> time, std::span<const double> error, double window_start,
                                double amplitude_floor) {
  Oscillation o;
  std::size_t first = 0;
  while (first < time.size() && time[first] < window_start) ++first;
  const std::size_t n = time.size() - first;
  if (n < 3) return o;
  double mean = 0.0;
  for (std::size_t i = first; i < time.size(); ++i) mean += error[i];
  mean /= static_cast<double>(n);
  const auto d = [&](std::size_t i) { return error[i] - mean; };

  // Zero crossings of the deviation, counted with hysteresis (a Schmitt trigger): the
  // sign changes only once |d| leaves a band of 10 % of the window's largest |d|, so a
  // small fast ripple on a slow oscillation (a rate-limited actuator chattering) does
  // not cut it into many short half-cycles. The crossing's time is the last zero
  // crossing (linearly interpolated) before the band was left.
  double largest = 0.0;
  for (std::size_t i = first; i < time.size(); ++i) largest = std::max(largest, std::abs(d(i)));
  const double band = std::max(amplitude_floor, 0.1 * largest);
  std::vector<double> crossings, amplitudes, mid_times;
  double peak = 0.0, last_zero = time[first];
  int side = 0;  // -1, +1 once outside the band
  for (std::size_t i = first; i < time.size(); ++i) {
    if (i > first && (d(i - 1) < 0.0) != (d(i) < 0.0))
      last_zero = time[i - 1] + (time[i] - time[i - 1]) * d(i - 1) / (d(i - 1) - d(i));
    const int now = d(i) > band ? 1 : d(i) < -band ? -1 : 0;
    if (now != 0 && now != side) {
      if (side != 0) {
        if (!crossings.empty()) {
          amplitudes.push_back(peak);
          mid_times.push_back(0.5 * (crossings.back() + last_zero));
        }
        crossings.push_back(last_zero);
        peak = 0.0;
      }
      side = now;
    }
    peak = std::max(peak, std::abs(d(i)));
  }
  // Half-cycles below the floor are noise about a settled loop: they end the count.
  std::size_t kept = 0;
  while (kept < amplitudes.size() && amplitudes[kept] >= amplitude_floor) ++kept;
  const bool decayed_to_noise = kept < amplitudes.size();
  o.half_cycles = static_cast<int>(kept);
  if (kept < 4) return o;
  o.period = 2.0 * (crossings[kept] - crossings[0]) / static_cast<double>(kept);
  // Least squares of ln A on t.
  double st = 0.0, sa = 0.0, stt = 0.0, sta = 0.0;
  for (std::size_t i = 0; i < kept; ++i) {
    const double a = std::log(amplitudes[i]);
    st += mid_times[i];
    sa += a;
    stt += mid_times[i] * mid_times[i];
    sta += mid_times[i] * a;
  }
  const double k = static_cast<double>(kept);
  const double sigma = (k * sta - st * sa) / (k * stt - st * st);
  o.ratio_per_period = std::exp(sigma * o.period);
  o.amplitude = amplitudes[kept - 1];
  // An oscillation that fell into the noise before the end of the run is decaying.
  o.oscillating = !decayed_to_noise;
  return o;
}

namespace {

SweepPoint classify(double kp, const ProportionalRun& r, const UltimateGainSettings& s) {
  SweepPoint p;
  p.kp = kp;
  p.completed = r.completed;
  double largest = 0.0;
  for (double e : r.error)
    if (std::isfinite(e)) largest = std::max(largest, std::abs(e));
  const double t_end = r.time.empty() ? 0.0 : r.time.back();
  const double from = std::max(s.window_from, t_end - s.window_fraction * (t_end - s.window_from));
  p.oscillation = analyse_oscillation(r.time, r.error, from, s.relative_floor * largest);
  p.unstable = !r.completed || (p.oscillation.oscillating && p.oscillation.ratio_per_period >= s.sustained_ratio);
  return p;
}

}  // namespace

UltimateGain find_ultimate_gain(const std::function<ProportionalRun(double kp)>& run, const UltimateGainSettings& s) {
  if (!(s.kp_min > 0.0) || !(s.kp_max > s.kp_min)) throw std::invalid_argument("find_ultimate_gain: 0 < kp_min < kp_max");
  if (s.grid < 2 || s.bisections < 0) throw std::invalid_argument("find_ultimate_gain: grid >= 2, bisections >= 0");
  UltimateGain u;
  const auto trial = [&](double kp) {
    u.runs.push_back(classify(kp, run(kp), s));
    return u.runs.back();
  };
  // Upwards over a geometric grid: the first stable gain, then the first unstable one.
  const double ratio = std::pow(s.kp_max / s.kp_min, 1.0 / (s.grid - 1));
  std::optional<SweepPoint> stable, unstable;
  for (int i = 0; i < s.grid && !unstable; ++i) {
    const double kp = i == s.grid - 1 ? s.kp_max : s.kp_min * std::pow(ratio, i);
    const SweepPoint p = trial(kp);
    if (!p.unstable) stable = p;
    else if (stable) unstable = p;
  }
  if (!stable) {
    u.message = fmt::format("every gain from {:g} to {:g} left the loop unstable (stopped or oscillating)", s.kp_min, s.kp_max);
    return u;
  }
  if (!unstable) {
    u.message = fmt::format("no sustained oscillation up to kp = {:g} (raise the upper kp bound)", s.kp_max);
    return u;
  }
  for (int b = 0; b < s.bisections; ++b) {
    const SweepPoint p = trial(std::sqrt(stable->kp * unstable->kp));
    (p.unstable ? unstable : stable) = p;
  }
  u.found = true;
  u.ku = unstable->kp;
  // The period of the oscillation at the bracket's top, or (if that run stopped before
  // oscillating) of the nearly undamped one just below it.
  const SweepPoint& with_period = unstable->oscillation.half_cycles >= 4 ? *unstable : *stable;
  u.tu = with_period.oscillation.period;
  if (!(u.tu > 0.0)) {
    u.found = false;
    u.message = fmt::format("the loop goes unstable at kp = {:g} without an oscillation whose period could be measured",
                            u.ku);
  }
  return u;
}

PidRule ziegler_nichols_pid(double ku, double tu) { return {0.6 * ku, 1.2 * ku / tu, 0.075 * ku * tu}; }
PidRule pessen_integral_rule(double ku, double tu) { return {0.7 * ku, 0.7 * ku / (0.4 * tu), 0.7 * ku * 0.15 * tu}; }

}  // namespace pasim::tuning
