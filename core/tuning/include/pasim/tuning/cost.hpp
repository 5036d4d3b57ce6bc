// The cost of one candidate controller in a tuning run (thesis 3.5.6): the integral
// of the loop's error over the run, and for a run that stopped early (capsize,
// pitch-pole, divergence) a penalty that ranks it behind every run that lasted, and
// that shrinks the longer it survived, so the search is led towards gains that hold
// the boat up longer before it finds gains that hold it up for good.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace pasim::tuning {

// IAE: integral of |e| dt; ISE: integral of e^2 dt (Astrom & Hagglund, "Advanced PID
// Control", 2006, section 4.4, criteria on the control error).
enum class ErrorNorm { absolute, squared };

std::string_view norm_name(ErrorNorm norm);  // "IAE", "ISE"

struct CostBreakdown {
  double integral = 0.0;  // of |e|^p over the simulated time (p = 1 IAE, 2 ISE)
  double penalty = 0.0;   // 0 for a run that reached its end time
  double total() const noexcept { return integral + penalty; }
};

// The cost of the error samples e(t) (t increasing, e in the measured quantity's
// display unit), trapezoidal in time. Each |e| is clipped to `penalty_error` (E), a
// bound no surviving run exceeds (docs/tuning.md), so that a run of duration T costs
//   completed:            J = int_0^T min(|e|, E)^p dt                    <= E^p T
//   stopped at t_s < T:   J = int_0^t_s min(|e|, E)^p dt + E^p T + E^p (T - t_s)
// The thesis charged "a high error value for each time step after the capsize" (3.5.6):
// the last term. The constant E^p T puts every stopped run behind every completed one;
// dJ/dt_s = min(|e(t_s)|, E)^p - E^p <= 0, so a stopped run that lasted longer never
// costs more. `stopped_at`: the time the run stopped (nullopt: it completed).
CostBreakdown tracking_cost(std::span<const double> time, std::span<const double> error, ErrorNorm norm,
                            double duration, std::optional<double> stopped_at, double penalty_error);

}  // namespace pasim::tuning
