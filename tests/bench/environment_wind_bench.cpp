// Cost of one environment sample through the wind plugins of issue 7 (a force model
// asks for several per evaluation: the sail's centre of effort, windage elements...):
// each model alone on a base wind, and the whole chain base -> gusts -> gradient ->
// turbulence. Query points and times cycle through a fixed set over a boat and within
// a step; turbulence is advanced once per 0.1 s "step" as the host does. The scheduled
// models see the time modulo 100 s, so their events keep coming round.
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "environment/gusts/gusts.hpp"
#include "environment/turbulence/turbulence.hpp"
#include "environment/wind_field/wind_field.hpp"
#include "environment/wind_gradient/wind_gradient.hpp"

using namespace pasim;

namespace {

struct Query {
  Vec3 point;
  double dt;
};
const std::vector<Query>& queries() {
  static const std::vector<Query> q = [] {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> xy(-3.0, 3.0), z(-6.0, 0.0), t(0.0, 0.1);
    std::vector<Query> v(256);
    for (auto& e : v) e = {Vec3(xy(rng), xy(rng), z(rng)), t(rng)};
    return v;
  }();
  return q;
}

const ConfigNode& node(const std::string& yaml) {
  static std::vector<std::unique_ptr<ConfigNode>> keep;
  keep.push_back(std::make_unique<ConfigNode>(load_config_text(yaml, "bench.yaml")));
  return *keep.back();
}
template <class Model>
Model make(const std::string& yaml) {
  const ConfigNode& root = node(yaml);
  return Model(Model::schema().decode(root.find("parameters"), root.where()));
}

// The wind field's file: 41 x 41 nodes over 2 km, 11 times over 10 min.
std::filesystem::path field_file() {
  const auto file = std::filesystem::temp_directory_path() / "pasim_environment_wind_bench_field.csv";
  std::ofstream out(file);
  out << "time_s,north_m,east_m,tws_kn,twd_deg\n";
  for (int k = 0; k <= 10; ++k)
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j)
        out << 60 * k << ',' << -1000 + 50 * i << ',' << -1000 + 50 * j << ',' << 8 + (i + j + k) % 5 << ','
            << (7 * i + 3 * j + k) % 30 << '\n';
  return file;
}

const std::string gusts_yaml =
    "parameters:\n"
    "  gusts:\n"
    "    - {time: 10 s, duration: 8 s, speed: 3 m/s, shift: 5 deg, front_speed: 5 m/s, travel_from: 0 deg}\n"
    "    - {time: 40 s, duration: 6 s, speed: -2 m/s, front_speed: 4 m/s, travel_from: 10 deg, width: 200 m}\n"
    "    - {time: 70 s, duration: 10 s, speed: 4 m/s}\n"
    "  shifts: [{time: 20 s, duration: 30 s, angle: 10 deg}]\n";

template <class Apply>
void run(benchmark::State& state, Apply&& apply, Environment* stepped = nullptr) {
  const auto& q = queries();
  std::size_t i = 0;
  double t0 = 0.0;
  for (auto _ : state) {
    EnvironmentSample s;
    s.wind_ned = Vec3(-5.0, -1.0, 0.0);
    apply(q[i].point, t0 + q[i].dt, s);
    benchmark::DoNotOptimize(s.wind_ned);
    if (++i == q.size()) {
      i = 0;
      t0 += 0.1;
      if (stepped) stepped->advance(t0);
    }
  }
}

void Gusts(benchmark::State& state) {
  const auto g = make<plugins::Gusts>(gusts_yaml);
  run(state, [&](const Vec3& p, double t, EnvironmentSample& s) { g.sample(p, std::fmod(t, 100.0), s); });
}
void Gradient(benchmark::State& state) {
  const auto g = make<plugins::WindGradient>("parameters: {twist: 0.5 deg/m}\n");
  run(state, [&](const Vec3& p, double t, EnvironmentSample& s) { g.sample(p, t, s); });
}
void Turbulence(benchmark::State& state) {
  auto turbulence = make<plugins::Turbulence>("parameters: {seed: 1}\n");
  run(state, [&](const Vec3& p, double t, EnvironmentSample& s) { turbulence.sample(p, t, s); }, &turbulence);
}
void Field(benchmark::State& state) {
  const auto f = make<plugins::WindField>("parameters: {file: " + field_file().string() + "}\n");
  run(state, [&](const Vec3& p, double t, EnvironmentSample& s) { f.sample(p, std::fmod(t, 600.0), s); });
}
void Chain(benchmark::State& state) {
  const auto f = make<plugins::WindField>("parameters: {file: " + field_file().string() + "}\n");
  const auto g = make<plugins::Gusts>(gusts_yaml);
  const auto gradient = make<plugins::WindGradient>("parameters: {twist: 0.5 deg/m}\n");
  auto turbulence = make<plugins::Turbulence>("parameters: {seed: 1}\n");
  run(state,
      [&](const Vec3& p, double t, EnvironmentSample& s) {
        f.sample(p, std::fmod(t, 600.0), s);
        g.sample(p, std::fmod(t, 100.0), s);
        gradient.sample(p, t, s);
        turbulence.sample(p, t, s);
      },
      &turbulence);
}

}  // namespace

BENCHMARK(Gusts);
BENCHMARK(Gradient);
BENCHMARK(Turbulence);
BENCHMARK(Field);
BENCHMARK(Chain);
