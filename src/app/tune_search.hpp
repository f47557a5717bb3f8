#pragma once
/// \file Coordinate-wise line search: maximises a noisy score over a few parameters, one parameter at a time.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace hw {

/// One parameter to tune.
struct TuneParam {
  std::string key;      ///< dotted parameter key
  double start = 0.0;   ///< starting value (the default)
  double lo = 0.0;      ///< smallest allowed value
  double hi = 1e6;      ///< largest allowed value
};

/// A point in parameter space.
using TunePoint = std::map<std::string, double>;

/// Scores several points at once (so they can run in parallel); higher is better.
using TuneBatch = std::function<std::vector<double>(const std::vector<TunePoint>&)>;

/// One evaluated point of the search, in the order they were evaluated.
struct TuneStep {
  std::string key;   ///< parameter being searched when this point was evaluated ("" for the start)
  TunePoint point;   ///< the point
  double score = 0;  ///< its score
};

/// The outcome of a search.
struct TuneOutcome {
  TunePoint start;               ///< starting point
  double start_score = 0;        ///< its score
  TunePoint best;                ///< best point found
  double best_score = 0;         ///< its score
  std::vector<TuneStep> trace;   ///< every evaluated point
  int passes = 0;                ///< passes over the parameters made
};

/// First step of the line search for a parameter at `x` with range [lo, hi]: half of |x|, or 1 when x = 0
/// (at most a quarter of a finite range).
double initial_step(double x, double lo, double hi);

/// Coordinate-wise line search: for each parameter in turn, try x +- step; move to a better neighbour and keep the
/// step (doubling it after two moves in the same direction), otherwise halve it; stop after `refinements` halvings.
/// Up to `passes` passes over all parameters, stopping early when a pass changes nothing. Points are cached.
TuneOutcome coordinate_search(const std::vector<TuneParam>& params, const TuneBatch& eval, int passes = 2,
                              int refinements = 3);

}  // namespace hw
