// Cost of one sample of the waves environment (plugins/environment/waves): elevation
// and orbital velocity at one point, for a regular Airy wave, a Gerstner wave (Kepler's
// equation solved at the point, and the particle's depth label below the surface), and
// JONSWAP seas of 100 components in deep and finite-depth water, at the surface and at a
// foil's depth. The points move along a track so that no two samples are the same.
#include <string>

#include <benchmark/benchmark.h>

#include "environment/waves/waves.hpp"

using namespace pasim;

namespace {

plugins::Waves make(const std::string& parameters) {
  static const auto schema = plugins::Waves::schema();
  const ConfigNode root = load_config_text("parameters: {" + parameters + "}\n", "bench.yaml");
  return plugins::Waves(schema.decode(root.find("parameters"), root.where()));
}

void run(benchmark::State& state, const plugins::Waves& waves, double depth) {
  double t = 0.0;
  Vec3 p(0.0, 0.0, depth);
  for (auto _ : state) {
    EnvironmentSample s;
    waves.sample(p, t, s);
    benchmark::DoNotOptimize(s);
    t += 1e-3;
    p.x() += 5e-3;  // 5 m/s
  }
}

void regular(benchmark::State& state) {
  static const auto w = make("spectrum: regular, height: 0.3 m, period: 2.5 s");
  run(state, w, static_cast<double>(state.range(0)) * 0.1);
}
BENCHMARK(regular)->Arg(0)->Arg(8);  // at the surface; 0.8 m down (a Moth's main foil)

void gerstner(benchmark::State& state) {
  static const auto w = make("spectrum: gerstner, height: 0.3 m, period: 2.5 s");
  run(state, w, static_cast<double>(state.range(0)) * 0.1);
}
BENCHMARK(gerstner)->Arg(-5)->Arg(8);  // in the air above it (surface particle); 0.8 m down

void jonswap_100(benchmark::State& state) {
  static const auto w = make("spectrum: jonswap, significant_height: 0.4 m, peak_period: 2.5 s, components: 100");
  run(state, w, static_cast<double>(state.range(0)) * 0.1);
}
BENCHMARK(jonswap_100)->Arg(0)->Arg(8);

void jonswap_100_spread_finite_depth(benchmark::State& state) {
  static const auto w = make("spectrum: jonswap, significant_height: 0.4 m, peak_period: 2.5 s, components: 100, "
                             "spreading: cos_2s, depth: 3 m");
  run(state, w, static_cast<double>(state.range(0)) * 0.1);
}
BENCHMARK(jonswap_100_spread_finite_depth)->Arg(0)->Arg(8);

}  // namespace
