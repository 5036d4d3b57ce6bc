// Pre-introduced adjustment data (thesis 3.5: "scripted" control): each owned
// adjustment follows a time table, linear between its points or held in steps, and
// held beyond the ends. The host still applies the adjustment's range and rate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pasim/plugin.hpp"

namespace pasim::plugins {

class Scripted final : public Autopilot {
 public:
  static ParameterSchema schema();
  explicit Scripted(const Parameters& parameters);
  std::vector<std::string> owned_adjustments() const override;
  void bind(const BindingContext& context) override;
  void control(const ControlInput& input, std::span<double> demands) override;
  // The scheduled value (SI) of schedule k at `time`.
  double value(std::size_t k, double time) const;

 private:
  struct Schedule {
    std::string adjustment, unit;
    units::Dimension dimension;
    std::optional<units::Dimension> checked_dimension;  // none: SI in the adjustment's own unit
    std::vector<double> times, values;  // values in SI
    bool steps = false;
    SourceLocation unit_where, adjustment_where;
  };
  std::vector<Schedule> schedules_;
};

}  // namespace pasim::plugins
