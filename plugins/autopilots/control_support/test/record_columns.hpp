// Step-response figures from recorded channels (tests/support/records.hpp reads them),
// for the autopilots' simulation tests, which check the closed loop on the record.
#pragma once

#include "records.hpp"  // tests/support: read_record

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace pasim::test {


// Step-response figures of y towards `final_value` from `initial` after time `from`.
struct StepFigures {
  double overshoot = 0.0;      // fraction of the step
  double settling_time = 0.0;  // s after `from`, 2 % of the step
  double steady_error = 0.0;   // final_value - last y
};

inline StepFigures step_figures(const std::vector<double>& t, const std::vector<double>& y, double from,
                                double initial, double final_value) {
  StepFigures f;
  const double step = final_value - initial;
  double last_outside = from;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from) continue;
    f.overshoot = std::max(f.overshoot, (y[i] - final_value) / step);
    if (std::abs(y[i] - final_value) > 0.02 * std::abs(step)) last_outside = t[i];
  }
  f.settling_time = last_outside - from;
  f.steady_error = final_value - y.back();
  return f;
}

// The largest |dy/dt| between records.
inline double largest_rate(const std::vector<double>& t, const std::vector<double>& y) {
  double r = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) r = std::max(r, std::abs(y[i] - y[i - 1]) / (t[i] - t[i - 1]));
  return r;
}

}  // namespace pasim::test
