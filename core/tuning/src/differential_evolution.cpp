#include "pasim/tuning/differential_evolution.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

namespace pasim::tuning {

namespace {

// The user-defined problem pagmo asks for: single objective, box bounds. pagmo copies
// it, so the objective is shared.
struct BoxProblem {
  std::shared_ptr<const Objective> objective;
  std::vector<double> lower, upper;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {(*objective)(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lower, upper}; }
  std::string get_name() const { return "pasim tuning cost"; }
};

DeGeneration summary(const pagmo::population& pop, unsigned generation) {
  DeGeneration g;
  g.generation = generation;
  g.evaluations = pop.get_problem().get_fevals();
  g.best_cost = pop.champion_f()[0];
  g.best = pop.champion_x();
  std::vector<double> f;
  for (const auto& v : pop.get_f()) f.push_back(v[0]);
  std::sort(f.begin(), f.end());
  g.median_cost = f.size() % 2 ? f[f.size() / 2] : 0.5 * (f[f.size() / 2 - 1] + f[f.size() / 2]);
  return g;
}

}  // namespace

DeResult minimise_de(const Objective& f, const std::vector<double>& lower, const std::vector<double>& upper,
                     const DeSettings& s, const std::function<void(const DeGeneration&)>& on_generation) {
  if (lower.empty() || lower.size() != upper.size()) throw std::invalid_argument("minimise_de: one upper bound per lower bound");
  for (std::size_t i = 0; i < lower.size(); ++i)
    if (!(lower[i] <= upper[i])) throw std::invalid_argument("minimise_de: a lower bound above its upper bound");
  if (s.population < 5) throw std::invalid_argument("minimise_de: pagmo's de needs a population of at least 5");
  if (s.variant < 1 || s.variant > 10) throw std::invalid_argument("minimise_de: variant 1 to 10");
  if (!(s.weight >= 0.0 && s.weight <= 1.0) || !(s.crossover >= 0.0 && s.crossover <= 1.0))
    throw std::invalid_argument("minimise_de: F and CR in [0, 1]");

  pagmo::problem problem{BoxProblem{std::make_shared<const Objective>(f), lower, upper}};
  // The initial population: uniform in the box, from the seed (pagmo's own generator).
  pagmo::population pop(std::move(problem), s.population, s.seed);
  // One generation per evolve(): the algorithm keeps its random engine between calls,
  // so G calls give the same sequence every time for the same seed. ftol = xtol = 0:
  // no early stop, exactly G generations.
  pagmo::de algorithm(1u, s.weight, s.crossover, s.variant, 0.0, 0.0, s.seed + 1u);
  DeResult r;
  r.initial = summary(pop, 0);
  r.history.push_back(r.initial);
  if (on_generation) on_generation(r.initial);
  for (unsigned g = 1; g <= s.generations; ++g) {
    pop = algorithm.evolve(pop);
    r.history.push_back(summary(pop, g));
    if (on_generation) on_generation(r.history.back());
  }
  r.best = pop.champion_x();
  r.best_cost = pop.champion_f()[0];
  r.evaluations = pop.get_problem().get_fevals();
  return r;
}

}  // namespace pasim::tuning
