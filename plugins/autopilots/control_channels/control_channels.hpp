// Control laws composed in the configuration from small blocks, in the manner of the
// channels of JSBSim's flight-control system (Berndt et al., "JSBSim Reference Manual",
// the <flight_control>/<autopilot> <channel>s of components: summers, gains, filters,
// switches, PIDs), for the boat's adjustments (thesis 3.5: autopilots "controlling the
// different elements onboard"; 3.5.6: a PID on heel managing flat and crew).
//
// Each channel is a list of named blocks; a block reads measured quantities
// (control_support/measured_quantity.hpp), the time, the adjustments' current values,
// constants or other blocks' outputs, by name, and a channel's outputs drive owned
// adjustments. The blocks are evaluated once per control period in the order of their
// dependencies; a block without direct feedthrough (a delay, a forward-Euler integrator)
// may close a loop, any other cycle is a configuration error. Discrete laws:
// control_support/blocks.hpp and pid_law.hpp; the block reference: README.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "blocks.hpp"
#include "measured_quantity.hpp"
#include "pasim/plugin.hpp"
#include "pid_law.hpp"
#include "quantity_text.hpp"

namespace pasim::plugins {

class ControlChannels final : public Autopilot {
 public:
  enum class Type {
    constant, time_table, gain, sum, lag, lead_lag, washout, integrator, delay, limiter, rate_limiter,
    dead_band, switch_, scheduled_gain, pid
  };

  static ParameterSchema schema();
  explicit ControlChannels(const Parameters& parameters);
  std::vector<std::string> owned_adjustments() const override;
  void bind(const BindingContext& context) override;
  void reset() override;
  void control(const ControlInput& input, std::span<double> demands) override;

  // The blocks' names in evaluation order.
  std::vector<std::string> evaluation_order() const;
  // A block's last output (SI) and its dimension once bound (nullopt: not known, e.g.
  // the output of a bare number).
  double output(std::string_view block) const;
  std::optional<units::Dimension> dimension(std::string_view block) const;

 private:
  using Dim = std::optional<units::Dimension>;
  // Where a block's input comes from.
  struct Reference {
    enum class Kind { literal, measured, adjustment, time, block } kind = Kind::literal;
    std::string text;  // as written
    SourceLocation where;
    control::TextQuantity literal;
    control::Measured measured{};
    std::string name;        // adjustment or block
    std::size_t index = 0;   // adjustment index (after bind) or block index
    double sign = 1.0;       // in a sum
    bool feedthrough = true;  // the reader's output at step k depends on this input at step k
  };
  struct Block {
    std::string name, channel;
    Type type{};
    SourceLocation where;  // of its name
    std::vector<Reference> inputs;  // by role, see the constructor
    // Parameters (SI) and their texts, for the dimension checks in bind().
    std::vector<control::TextQuantity> quantities;
    std::vector<double> times, values, at;  // time_table; scheduled_gain (at, values = gains)
    bool steps = false, wrap = false, above = true;
    control::Discretisation method = control::Discretisation::tustin;
    double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
    control::PidGains gains;
    std::optional<control::TextQuantity> offset;
    // State.
    control::FirstOrderFilter filter;
    control::RateLimiter rate_limiter;
    control::Hysteresis hysteresis;
    control::PidLaw law;
    double memory = 0.0;  // delay
    bool started = false;
    Dim dimension;
  };
  struct Output {
    std::string adjustment;
    SourceLocation adjustment_where, from_where;
    std::size_t block = 0, index = 0;
  };

  Reference read_reference(const std::string& text, const SourceLocation& where) const;
  void resolve(Reference& r, const std::string& reader);
  void order_blocks();
  // A reference's value at this period: a delayed block input gives the block's previous
  // output (value) or, once every block has its output, its current one (current_value).
  double value(const Reference& r, const ControlInput& in) const;
  double current_value(const Reference& r, const ControlInput& in) const;
  Dim dimension_of(const Reference& r) const;
  void infer_dimension(Block& b);
  double evaluate(Block& b, const ControlInput& in);
  void commit(Block& b, const ControlInput& in);

  std::vector<Block> blocks_;
  std::vector<std::size_t> order_;
  std::vector<Output> outputs_;
  std::vector<double> out_, previous_;
  std::vector<bool> has_previous_;
  std::vector<std::optional<units::Dimension>> adjustment_dimensions_;
};

}  // namespace pasim::plugins
