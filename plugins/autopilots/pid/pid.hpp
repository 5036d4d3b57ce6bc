// PID loops on boat adjustments (thesis 3.5.2: "PID control algorithms ... can be
// applied to the different elements present onboard (mainly steering devices)"; 3.5.6:
// the heading kept by a PID on the rudder). Each loop measures one quantity by name
// (control/measured_quantity.hpp), compares it with a set-point (constant or a time
// table) and drives one adjustment through the discrete PID law of
// control/pid_law.hpp, its gains optionally scheduled against another measured
// quantity. The host then applies the adjustment's range and maximum rate; the law
// reads the adjustment back, so windup from those limits is caught too.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "measured_quantity.hpp"
#include "pasim/plugin.hpp"
#include "pid_law.hpp"
#include "quantity_text.hpp"

namespace pasim::plugins {

class Pid final : public Autopilot {
 public:
  static ParameterSchema schema();
  explicit Pid(const Parameters& parameters);
  std::vector<std::string> owned_adjustments() const override;
  void bind(const BindingContext& context) override;
  void reset() override;
  void control(const ControlInput& input, std::span<double> demands) override;

  std::size_t loop_count() const noexcept { return loops_.size(); }
  // Loop k's set-point (SI) at `time`, and its gains (SI, with the loop's sign) at a
  // value of the scheduling quantity (ignored without a schedule).
  double setpoint(std::size_t k, double time) const;
  control::PidGains gains(std::size_t k, double scheduling_value) const;
  const control::PidLaw& law(std::size_t k) const { return loops_[k].law; }

 private:
  struct GainPoint {
    double at = 0.0;  // SI value of the scheduling quantity
    control::TextQuantity kp, ki, kd;
  };
  struct Loop {
    std::string adjustment;
    SourceLocation adjustment_where;
    std::size_t index = 0;
    control::Measured measured{};
    std::vector<double> setpoint_times, setpoint_values;  // one point for a constant
    std::vector<control::TextQuantity> setpoint_texts;
    bool setpoint_steps = false;
    std::optional<control::Measured> schedule;
    std::vector<GainPoint> points;  // one without a schedule
    std::vector<double> at, kp, ki, kd;  // SI, signed, for held_linear
    double sign = 1.0;
    std::optional<control::TextQuantity> offset;
    std::optional<control::TextQuantity> output_min, output_max;  // none: the adjustment's range
    SourceLocation limits_where;
    control::PidLaw law;
  };
  std::vector<Loop> loops_;
};

}  // namespace pasim::plugins
