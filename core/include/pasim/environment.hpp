// Environment plugins: wind, current, waves. Several may be active; each adds what it
// models to the sample (a wind model sets the wind, a sea state the surface).
#pragma once

#include <span>
#include <string_view>

#include "pasim/api.hpp"
#include "pasim/state.hpp"

namespace pasim {

class BOOST_SYMBOL_VISIBLE Environment : public Plugin {
 public:
  static constexpr PluginKind plugin_kind = PluginKind::environment;
  // Adds this model's contribution at `point_ned` (m) and `time` (s). Pure: called
  // many times per step.
  virtual void sample(const Vec3& point_ned, double time, EnvironmentSample& sample) const = 0;
  // Once per accepted step (gust schedules, operator overrides, random processes).
  virtual void advance(double /*time*/) {}
  // An operator's command at run time (the console's "TWS 14 kn", "gust now"): a name
  // and its values in SI. Called between steps on the simulation's thread, never
  // during an evaluation; true when this model took it. Each model documents its own.
  virtual bool command(std::string_view /*name*/, std::span<const double> /*values*/) { return false; }
};

}  // namespace pasim
