// What a plugin may ask the host when it is attached to a boat and a run.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "pasim/error.hpp"
#include "pasim/state.hpp"
#include "pasim/units.hpp"

namespace pasim {

// A connection between elements, written in a boat file as element.output
// (`flap_signal: wand.flap_rad`): the reader lists `element` in depends_on() and
// resolves it with BindingContext::signal() in bind().
struct SignalReference {
  std::string element, output;
};

// Empty text: no connection. Anything but element.output is a ConfigError at `where`.
inline std::optional<SignalReference> parse_signal_reference(const std::string& text, const SourceLocation& where) {
  if (text.empty()) return std::nullopt;
  const auto dot = text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == text.size() || text.find('.', dot + 1) != std::string::npos)
    throw ConfigError(where, "expected element.output, e.g. wand.flap_rad; found '" + text + "'");
  return SignalReference{text.substr(0, dot), text.substr(dot + 1)};
}

class BOOST_SYMBOL_VISIBLE BindingContext {
 public:
  virtual ~BindingContext() = default;
  // Index of the boat's adjustment `name` in AdjustmentValues. Throws ConfigError at
  // `where` (the parameter that named it) when the boat has no such adjustment.
  virtual std::size_t adjustment(std::string_view name, const SourceLocation& where) const = 0;
  // Index of output `output` of element `element` in ForceInput::signals. The
  // element must be one this model depends on (ForceModel::depends_on()).
  virtual std::size_t signal(std::string_view element, std::string_view output,
                             const SourceLocation& where) const = 0;
  // The boat's mass properties at the start of the run (parts plus crew).
  virtual const MassProperties& initial_mass() const = 0;
  // The physical dimension of adjustment `index` (angle, length, none...), so a
  // controller can check the units it was given; nullopt when the context cannot tell.
  virtual std::optional<units::Dimension> adjustment_dimension(std::size_t index) const {
    (void)index;
    return std::nullopt;
  }
  // The range (minimum, maximum; SI) of adjustment `index` in the boat file, which the
  // host holds every demand within; nullopt when the context cannot tell.
  virtual std::optional<std::pair<double, double>> adjustment_range(std::size_t index) const {
    (void)index;
    return std::nullopt;
  }
};

}  // namespace pasim
