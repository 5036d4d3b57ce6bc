// The coordinates of the packed rigid-body state (host::pack: position NED, attitude,
// body velocity, body rates) by name, with their SI dimensions: the vocabulary of
// `pasim linearise`, its gain files and the lqr autopilot.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "pasim/units.hpp"

namespace pasim {

inline constexpr std::array<std::string_view, 12> state_names = {
    "north", "east", "down", "heel", "pitch", "heading", "u", "v", "w", "p", "q", "r"};

// Index in the packed state of a name in state_names.
inline std::optional<int> find_state(std::string_view name) {
  for (std::size_t i = 0; i < state_names.size(); ++i)
    if (state_names[i] == name) return static_cast<int>(i);
  return std::nullopt;
}

// SI unit and dimension of each packed state (m, rad, m/s, rad/s).
inline const char* state_unit(int index) {
  static const char* const units_of[] = {"m", "rad", "m/s", "rad/s"};
  return units_of[index / 3];
}
inline units::Dimension state_dimension(int index) {
  using D = units::Dimension;
  switch (index / 3) {
    case 0: return D::length();
    case 1: return D::angle();
    case 2: return D::length() / D::time();
    default: return D::angle() / D::time();
  }
}
// Angles (heel, pitch, heading): differences are wrapped to (-pi, pi].
inline bool is_angle_state(int index) { return index >= 3 && index < 6; }

}  // namespace pasim
