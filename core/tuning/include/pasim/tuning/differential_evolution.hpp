// Differential Evolution (Storn & Price, "Differential Evolution - a simple and
// efficient heuristic for global optimization over continuous spaces", J. Global
// Optimization 11, 1997) on a box, through pagmo2's `de` (Biscani & Izzo, "A parallel
// global multiobjective framework for optimization: pagmo", JOSS 5(53), 2020): the
// thesis's search for the heel PID's gains (3.5.6). One generation per call to pagmo,
// so that each can be reported; seeded, so a run is reproducible.
#pragma once

#include <functional>
#include <vector>

namespace pasim::tuning {

struct DeSettings {
  unsigned generations = 20;
  unsigned population = 12;  // pagmo's de needs at least 5
  unsigned seed = 1;         // the initial population and the search
  double weight = 0.8;       // F, the differential weight
  double crossover = 0.9;    // CR
  // pagmo's variants: 1 best/1/exp, 2 rand/1/exp, 3 rand-to-best/1/exp, 4 best/2/exp,
  // 5 rand/2/exp, 6 best/1/bin, 7 rand/1/bin (Storn & Price's DE/rand/1/bin), 8
  // rand-to-best/1/bin, 9 best/2/bin, 10 rand/2/bin.
  unsigned variant = 2;
};

struct DeGeneration {
  unsigned generation = 0;  // 0: the initial population
  unsigned long long evaluations = 0;  // so far
  double best_cost = 0.0;
  std::vector<double> best;
  double median_cost = 0.0;  // of the population
};

struct DeResult {
  std::vector<double> best;
  double best_cost = 0.0;
  DeGeneration initial;  // the initial (random) population's best
  std::vector<DeGeneration> history;  // initial population, then every generation
  unsigned long long evaluations = 0;
};

using Objective = std::function<double(const std::vector<double>&)>;

// Minimises f over lower <= x <= upper (lower[i] == upper[i] holds x[i]). Throws
// std::invalid_argument for bad settings or bounds.
DeResult minimise_de(const Objective& f, const std::vector<double>& lower, const std::vector<double>& upper,
                     const DeSettings& settings, const std::function<void(const DeGeneration&)>& on_generation = {});

}  // namespace pasim::tuning
