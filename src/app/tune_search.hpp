#pragma once
/// \file Coordinate-wise line search: maximises a noisy score over a few parameters, one parameter at a time.
#include <cstdint>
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

/// Scores already computed, shared by the searches of one tuning (a point is never run twice).
using TuneCache = std::map<TunePoint, double>;

/// One start of a multi-start search and where its line search ended.
struct TuneStart {
  TunePoint start;          ///< starting point
  double start_score = 0;   ///< its score
  TunePoint best;           ///< best point its search found
  double best_score = 0;    ///< its score
  int passes = 0;           ///< passes its search made
};

/// The outcome of a multi-start search: the best over all starts, and each start's result.
struct MultiStartOutcome {
  TuneOutcome best;               ///< the search (start, trace of every start, passes) that found the best point
  std::vector<TuneStart> starts;  ///< every start in order; starts[0] is the parameters' own start (the defaults)
  std::size_t points = 0;         ///< distinct points evaluated over all starts
};

/// First step of the line search for a parameter at `x` with range [lo, hi]: half of |x|, or 1 when x = 0
/// (at most a quarter of a finite range).
double initial_step(double x, double lo, double hi);

/// Coordinate-wise line search: for each parameter in turn, try x +- step; move to a better neighbour and keep the
/// step (doubling it after two moves in the same direction), otherwise halve it; stop after `refinements` halvings.
/// Up to `passes` passes over all parameters, stopping early when a pass changes nothing. Points are cached.
TuneOutcome coordinate_search(const std::vector<TuneParam>& params, const TuneBatch& eval, int passes = 2,
                              int refinements = 3);

/// The same from `start` (clamped to the ranges), scoring through `cache` (points already in it are not re-run;
/// the trace lists only the points this search evaluated).
TuneOutcome coordinate_search_from(const std::vector<TuneParam>& params, const TunePoint& start, const TuneBatch& eval,
                                   TuneCache& cache, int passes, int refinements);

/// `starts` random starting points: the first is the parameters' own start; each further one draws every parameter
/// from `seed`'s stream: log-uniform in [x/4, 4x] around a positive start x, uniform in [lo, lo + 2] around 0, and
/// clamped to [lo, hi].
std::vector<TunePoint> tune_starts(const std::vector<TuneParam>& params, int starts, std::uint64_t seed);

/// Coordinate search from each of tune_starts(params, starts, seed), sharing one cache; the best point over all
/// starts wins (the earliest start on ties).
MultiStartOutcome multi_start_search(const std::vector<TuneParam>& params, const TuneBatch& eval, int starts,
                                     std::uint64_t seed, int passes = 2, int refinements = 3);

}  // namespace hw
