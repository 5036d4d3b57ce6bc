// A true wind read from a CSV file over position (north, east) and, optionally, time:
// bilinear in space, linear in time, held (or refused) outside. A base wind like
// constant_wind: it sets the wind in the sample, so list it first. README.md.
#pragma once

#include <atomic>
#include <optional>

#include "pasim/physics/interpolation.hpp"
#include "pasim/plugin.hpp"

namespace pasim::plugins {

class WindField final : public Environment {
 public:
  static ParameterSchema schema();
  explicit WindField(const Parameters& parameters);
  void sample(const Vec3& point_ned, double time, EnvironmentSample& sample) const override;

  // The field's horizontal wind (north, east; m/s) at a point and time, held at the
  // edges; `inside` tells whether the point and time were within the file's ranges.
  Vec3 wind(double north, double east, double time, bool* inside = nullptr) const;
  bool steady() const { return !has_time_; }
  // How many samples fell outside the field (the flag of `outside: hold`).
  long long samples_outside() const { return outside_count_.load(std::memory_order_relaxed); }

 private:
  std::optional<physics::GridInterpolator> grid_;  // axes ([time,] north, east), outputs wind north, east
  bool has_time_ = false;
  bool stop_outside_ = false;
  mutable std::atomic<long long> outside_count_{0};
};

}  // namespace pasim::plugins
