#include "pasim/tuning/cost.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pasim::tuning {

std::string_view norm_name(ErrorNorm norm) { return norm == ErrorNorm::absolute ? "IAE" : "ISE"; }

CostBreakdown tracking_cost(std::span<const double> time, std::span<const double> error, ErrorNorm norm,
                            double duration, std::optional<double> stopped_at, double penalty_error) {
  if (time.size() != error.size()) throw std::invalid_argument("tracking_cost: one error per time");
  if (!(penalty_error > 0.0)) throw std::invalid_argument("tracking_cost: the penalty error must be > 0");
  const auto power = [norm](double e) { return norm == ErrorNorm::absolute ? e : e * e; };
  const auto clipped = [&](double e) {
    // A non-finite error (a diverged state) counts as the bound.
    return power(std::isfinite(e) ? std::min(std::abs(e), penalty_error) : penalty_error);
  };
  CostBreakdown c;
  for (std::size_t i = 1; i < time.size(); ++i)
    c.integral += 0.5 * (clipped(error[i - 1]) + clipped(error[i])) * (time[i] - time[i - 1]);
  if (stopped_at) {
    const double e_max = power(penalty_error);
    const double remaining = std::max(0.0, duration - *stopped_at);
    c.penalty = e_max * duration + e_max * remaining;
  }
  return c;
}

}  // namespace pasim::tuning
