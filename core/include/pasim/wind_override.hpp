// The operator's override of a base wind model's speed and direction (the console's
// "TWS 14 kn", "TWD 100 deg"), shared by constant_wind and wind_schedule through
// Environment::command:
//   tws [m/s]  holds the true wind speed (>= 0) from the next step on;
//   twd [rad]  holds the direction the wind comes from;
//   release [] returns both to the model's own.
#pragma once

#include <cmath>
#include <optional>
#include <span>
#include <string_view>

#include "pasim/state.hpp"

namespace pasim {

struct WindOverride {
  std::optional<double> tws, twd;  // m/s; rad, from, clockwise from north

  // True when the command is one of the above with valid values.
  bool command(std::string_view name, std::span<const double> values) {
    if (name == "release" && values.empty()) {
      tws.reset();
      twd.reset();
      return true;
    }
    if (values.size() != 1 || !std::isfinite(values[0])) return false;
    if (name == "tws" && values[0] >= 0.0) {
      tws = values[0];
      return true;
    }
    if (name == "twd") {
      twd = values[0];
      return true;
    }
    return false;
  }
  bool active() const noexcept { return tws || twd; }
  // The wind over the earth (NED, m/s) from a model's own speed and direction, with the
  // override applied: wind from direction d moves the air toward d + 180 deg.
  Vec3 wind_ned(double model_tws, double model_twd) const {
    const double speed = tws.value_or(model_tws), from = twd.value_or(model_twd);
    return Vec3(-speed * std::cos(from), -speed * std::sin(from), 0.0);
  }
};

}  // namespace pasim
