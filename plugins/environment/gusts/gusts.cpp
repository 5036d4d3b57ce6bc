#include "gusts.hpp"

#include <algorithm>
#include <cmath>

namespace pasim::plugins {

namespace {
constexpr double two_pi = 2.0 * units::pi;

void add_track_fields(ParameterSchema& s, const char* what) {
  s.real("time", "s", std::string("when the ") + what + " starts at `origin` (everywhere, if it does not travel)")
      .at_least(0.0);
  s.real("front_speed", "m/s", "speed of its front over the water, towards travel_from + 180 deg; 0: it is met "
                               "everywhere at once")
      .with_default(0.0)
      .at_least(0.0);
  s.real("travel_from", "rad", "where it comes from, clockwise from north, like twd (needed when front_speed > 0)")
      .with_default(0.0)
      .in_range(-two_pi, two_pi);
  s.vector("origin", "m", "north and east of the point its front passes at `time`")
      .with_length(2)
      .with_default(std::vector<double>{0.0, 0.0});
  s.real("width", "m", "full width across its track, 1 - cosine fading to the sides; 0: unbounded")
      .with_default(0.0)
      .at_least(0.0);
}

ParameterSchema gust_schema() {
  ParameterSchema s;
  add_track_fields(s, "gust");
  s.real("duration", "s", "length of the 1 - cosine at a fixed point (rise and fall)").above(0.0);
  s.real("speed", "m/s", "peak change of the wind speed, halfway through (negative: a lull)").in_range(-100.0, 100.0);
  s.real("shift", "rad", "peak change of direction with the gust (positive veers: clockwise, twd grows)")
      .with_default(0.0)
      .in_range(-units::pi, units::pi);
  return s;
}

ParameterSchema shift_schema() {
  ParameterSchema s;
  add_track_fields(s, "shift");
  s.real("duration", "s", "length of the ramp at a fixed point (0: a step)").with_default(0.0).at_least(0.0);
  s.real("angle", "rad", "change of direction, kept after the ramp (positive veers: clockwise, twd grows)")
      .in_range(-units::pi, units::pi);
  s.choice("shape", {"linear", "cosine"}, "the ramp: linear, or 1 - cosine (MIL-F-8785C 3.7.4, smooth at both ends)")
      .with_default(std::string("linear"));
  return s;
}

Gusts::Track read_track(const Parameters& e) {
  Gusts::Track t;
  t.time = e.real("time");
  t.front_speed = e.real("front_speed");
  t.travel_from = e.real("travel_from");
  t.width = e.real("width");
  const std::vector<double>& o = e.vector("origin");
  t.origin_north = o[0];
  t.origin_east = o[1];
  if (t.front_speed > 0.0 && !e.given("travel_from"))
    e.fail("travel_from", "give travel_from: a travelling event (front_speed > 0) needs the direction it comes from");
  if (t.front_speed == 0.0 && e.given("travel_from"))
    e.fail("travel_from", "only used with front_speed > 0 (the event is otherwise met everywhere at once)");
  return t;
}

// Time since the event's front passed the point (s), and its weight across the track
// (1 on the track line). The front moves at c along d = -(cos from, sin from): a point
// at along-track distance s = (p - origin) . d meets it at time + s / c.
struct Local {
  double since = 0.0, weight = 1.0;
};
Local local(const Gusts::Track& t, const Vec3& p, double time) {
  if (t.front_speed == 0.0) return {time - t.time, 1.0};
  const double dn = p.x() - t.origin_north, de = p.y() - t.origin_east;
  const double c = std::cos(t.travel_from), s = std::sin(t.travel_from);
  const double along = -(dn * c + de * s);  // downwind of the origin: > 0
  Local l{time - t.time - along / t.front_speed, 1.0};
  if (t.width > 0.0) {
    const double across = -dn * s + de * c;  // distance from the track line (the fade is symmetric)
    l.weight = std::abs(across) >= 0.5 * t.width ? 0.0 : 0.5 * (1.0 + std::cos(two_pi * across / t.width));
  }
  return l;
}
}  // namespace

ParameterSchema Gusts::schema() {
  ParameterSchema s;
  s.records("gusts", gust_schema(), "1 - cosine gusts of speed and direction (EASA CS-25.341(a) shape in time)")
      .with_default(ParameterRecords{});
  s.records("shifts", shift_schema(), "persistent direction shifts, ramped").with_default(ParameterRecords{});
  return s;
}

Gusts::Gusts(const Parameters& p) {
  for (const Parameters& e : p.records("gusts")) {
    Gust g;
    g.track = read_track(e);
    g.duration = e.real("duration");
    g.speed = e.real("speed");
    g.shift = e.real("shift");
    gusts_.push_back(g);
  }
  for (const Parameters& e : p.records("shifts")) {
    Shift s;
    s.track = read_track(e);
    s.duration = e.real("duration");
    s.angle = e.real("angle");
    s.cosine = e.text("shape") == "cosine";
    shifts_.push_back(s);
  }
}

Gusts::Change Gusts::change(const Vec3& p, double time) const {
  Change c;
  for (const Gust& g : gusts_) {
    const Local l = local(g.track, p, time);
    if (l.since <= 0.0 || l.since >= g.duration || l.weight == 0.0) continue;
    // CS-25.341(a): U = U_ds / 2 (1 - cos(pi s / H)) over 0 <= s <= 2H; here in time at a
    // point, with 2H / V = duration.
    const double shape = 0.5 * (1.0 - std::cos(two_pi * l.since / g.duration)) * l.weight;
    c.speed += g.speed * shape;
    c.direction += g.shift * shape;
  }
  for (const Shift& s : shifts_) {
    const Local l = local(s.track, p, time);
    if (l.since <= 0.0 || l.weight == 0.0) continue;
    double ramp = 1.0;
    if (l.since < s.duration) {
      const double x = l.since / s.duration;
      // MIL-F-8785C 3.7.4: v = v_m / 2 (1 - cos(pi x / d_m)) for 0 <= x <= d_m.
      ramp = s.cosine ? 0.5 * (1.0 - std::cos(units::pi * x)) : x;
    }
    c.direction += s.angle * ramp * l.weight;
  }
  return c;
}

void Gusts::sample(const Vec3& p, double time, EnvironmentSample& s) const {
  if (gusts_.empty() && shifts_.empty()) return;
  const Change c = change(p, time);
  if (c.speed == 0.0 && c.direction == 0.0) return;
  // The wind already in the sample, horizontal part: speed U and the direction it moves
  // to. A veer of delta (twd + delta) turns the air velocity by +delta about the down
  // axis: (x, y) -> (x cos - y sin, x sin + y cos).
  const double wn = s.wind_ned.x(), we = s.wind_ned.y();
  const double speed = std::hypot(wn, we);
  double un, ue;  // unit vector the air moves along
  if (speed > 1e-9) {
    un = wn / speed;
    ue = we / speed;
  } else {
    // A calm: only a travelling gust has a direction (it blows the way it travels); the
    // first one active here gives it.
    const Gust* from = nullptr;
    for (const Gust& g : gusts_) {
      const Local l = local(g.track, p, time);
      if (g.track.front_speed > 0.0 && l.since > 0.0 && l.since < g.duration && l.weight > 0.0) {
        from = &g;
        break;
      }
    }
    if (!from) return;
    un = -std::cos(from->track.travel_from);
    ue = -std::sin(from->track.travel_from);
  }
  const double new_speed = std::max(0.0, speed + c.speed);
  const double cd = std::cos(c.direction), sd = std::sin(c.direction);
  s.wind_ned.x() = new_speed * (un * cd - ue * sd);
  s.wind_ned.y() = new_speed * (un * sd + ue * cd);
}

bool Gusts::command(std::string_view name, std::span<const double> values) {
  if (values.size() != 2 || !std::isfinite(values[0]) || !(values[1] >= 0.0) || !std::isfinite(values[1])) return false;
  if (name == "gust" && values[1] > 0.0) {
    Gust g;
    g.speed = values[0];
    g.duration = values[1];
    trigger(g);
    return true;
  }
  if (name == "shift") {
    Shift s;
    s.angle = values[0];
    s.duration = values[1];
    trigger(s);
    return true;
  }
  return false;
}

void Gusts::trigger(const Gust& gust, double delay) {
  const std::lock_guard lock(pending_mutex_);
  pending_gusts_.emplace_back(gust, delay);
}

void Gusts::trigger(const Shift& shift, double delay) {
  const std::lock_guard lock(pending_mutex_);
  pending_shifts_.emplace_back(shift, delay);
}

void Gusts::advance(double time) {
  const std::lock_guard lock(pending_mutex_);
  for (auto& [g, delay] : pending_gusts_) {
    g.track.time = time + delay;
    gusts_.push_back(g);
  }
  for (auto& [s, delay] : pending_shifts_) {
    s.track.time = time + delay;
    shifts_.push_back(s);
  }
  pending_gusts_.clear();
  pending_shifts_.clear();
}

}  // namespace pasim::plugins

PASIM_PLUGIN(pasim::plugins::Gusts, "1.0",
             "1 - cosine gusts and ramped direction shifts on the wind in the sample, optionally travelling downwind")
