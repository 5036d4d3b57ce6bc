// Discrete gusts and direction shifts at scheduled times, optionally travelling over
// the water: a modifier of the wind already in the sample (list it after the base wind).
// Gust shape: the "1 - cosine" discrete gust (EASA CS-25.341(a), formerly JAR-25.341)
// in time at a point, applied to the wind speed and direction; shifts: ramps of
// direction that persist, linear or the 1 - cosine ramp of MIL-F-8785C sec. 3.7.4.
// Formulas, composition and sources: README.md beside this file.
#pragma once

#include <mutex>
#include <vector>

#include "pasim/plugin.hpp"

namespace pasim::plugins {

class Gusts final : public Environment {
 public:
  // Where and when an event is met: at `time` its front passes `origin` (north, east; m).
  // front_speed 0: everywhere at once; otherwise the front moves at front_speed towards
  // travel_from + 180 deg (a gust blown downwind), so a point a distance s further along
  // meets it s / front_speed later. width 0: an unbounded front; otherwise the event
  // fades across its track with a 1 - cosine of that full width.
  struct Track {
    double time = 0.0, front_speed = 0.0, travel_from = 0.0, width = 0.0;
    double origin_north = 0.0, origin_east = 0.0;
  };
  // A 1 - cosine gust: peak speed change (m/s, may be negative: a lull) and direction
  // change (rad, positive veers: clockwise, twd grows) halfway through `duration`.
  struct Gust {
    Track track;
    double duration = 1.0, speed = 0.0, shift = 0.0;
  };
  // A persistent shift: the direction changes by `angle` (rad, positive veers) along a
  // ramp of `duration` (0: a step), linear or 1 - cosine, and stays changed.
  struct Shift {
    Track track;
    double duration = 0.0, angle = 0.0;
    bool cosine = false;
  };

  static ParameterSchema schema();
  explicit Gusts(const Parameters& parameters);
  void sample(const Vec3& point_ned, double time, EnvironmentSample& sample) const override;
  void advance(double time) override;

  // Speed change (m/s) and direction change (rad) at a point and time.
  struct Change {
    double speed = 0.0, direction = 0.0;
  };
  Change change(const Vec3& point_ned, double time) const;

  // Operator override (a console, a test): queue a gust or a shift that starts where it
  // is given but `delay` seconds after the next accepted step (the next advance()),
  // rather than at its scheduled time. Safe to call from another thread: the queue is
  // drained by advance() on the simulation thread, so sample() never sees a half-added
  // event and never changes the wind inside an integrator step.
  void trigger(const Gust& gust, double delay = 0.0);
  void trigger(const Shift& shift, double delay = 0.0);
  // Environment::command: "gust" [speed change m/s, duration s] and "shift" [angle rad,
  // duration s], everywhere at once, starting at the next step.
  bool command(std::string_view name, std::span<const double> values) override;
  std::size_t gust_count() const { return gusts_.size(); }
  std::size_t shift_count() const { return shifts_.size(); }

 private:
  std::vector<Gust> gusts_;
  std::vector<Shift> shifts_;
  std::mutex pending_mutex_;
  std::vector<std::pair<Gust, double>> pending_gusts_;
  std::vector<std::pair<Shift, double>> pending_shifts_;
};

}  // namespace pasim::plugins
