// The heel controller of thesis 3.5.6 ("Unstable Boats"): a PID on the heel error
// computes a control variable u in [-1, 1] that manages a "roll moment variation
// procedure" on two adjustments, the sail's flat (depowering, thesis appendix D) and
// the crew's athwartships position crew_y (hiking):
//
//   overpowered (u > 0): decrease flat if it can be decreased, else move the crew
//                        outboard, until the requirement u is met or the crew is out;
//   underpowered (u < 0): increase flat if it can be increased, else move the crew
//                        inboard, until u is met or the crew is in.
//
// Both adjustments are normalised to their ranges (flat 0.1-1, crew 0-1.25 m in the
// thesis), f = (flat - flat_min) / (flat_max - flat_min) and c = (y - inboard) /
// (outboard - inboard), and the procedure's achieved level is L = c - f in [-1, 1]
// (-1: full power, crew in; +1: flat at its minimum, crew out). "The change rate on both
// variables is normalised in order to generate the same response per unit change in
// the transitional area every time the PID variable changes" (3.5.6): L moves towards
// u at most at `rate` (fraction of the ranges per second), whichever variable moves.
//
// `allocation: priority` is the procedure above, step by step (flat first, then crew, in
// both directions). `allocation: split` is the static reading of it: u in [-1, 0] moves
// the crew (flat at its maximum), u in [0, 1] moves flat (crew out), hike first and then
// depower. Starting with the crew out and full power (the thesis's table B.1 has the crew
// at 1.25 m and flat 0.87) both give the same motion. See README.md.
#pragma once

#include <string>
#include <vector>

#include "pasim/plugin.hpp"
#include "pid_law.hpp"

namespace pasim::plugins {

class HeelController final : public Autopilot {
 public:
  enum class Allocation { priority, split };
  // Normalised flat f and crew position c, each in [0, 1].
  struct Trim {
    double flat = 1.0, crew = 1.0;
    double level() const noexcept { return crew - flat; }
  };
  // The trim that moves `from` by `change` of the level L = c - f, in `mode` (both clamped to [0, 1]).
  static Trim allocate(Allocation mode, const Trim& from, double change);

  static ParameterSchema schema();
  explicit HeelController(const Parameters& parameters);
  std::vector<std::string> owned_adjustments() const override;
  void bind(const BindingContext& context) override;
  void reset() override;
  void control(const ControlInput& input, std::span<double> demands) override;

  // The normalised trim of adjustment values (flat, crew_y), and back.
  Trim normalise(double flat, double crew_y) const;
  double flat_value(const Trim& t) const { return flat_min_ + t.flat * (flat_max_ - flat_min_); }
  double crew_value(const Trim& t) const { return crew_inboard_ + t.crew * (crew_outboard_ - crew_inboard_); }
  // The last PID output u (the requirement) and the law.
  double requirement() const noexcept { return requirement_; }
  const control::PidLaw& law() const noexcept { return law_; }

 private:
  std::string flat_name_, crew_name_;
  SourceLocation flat_where_, crew_where_;
  std::size_t flat_index_ = 0, crew_index_ = 0;
  double target_heel_ = 0.0;
  double windward_ = 1.0;  // +1: the crew hikes to starboard (outboard > inboard), -1: to port
  control::PidGains gains_;
  double flat_min_ = 0.1, flat_max_ = 1.0, crew_inboard_ = 0.0, crew_outboard_ = 1.25;
  double rate_ = 0.5;  // 1/s
  Allocation allocation_ = Allocation::priority;
  control::PidLaw law_;
  double requirement_ = 0.0;
};

}  // namespace pasim::plugins
