#include "src/app/tune_search.hpp"

#include <algorithm>
#include <cmath>

#include "src/core/rng.hpp"

namespace hw {
namespace {

/// Rounds to 6 significant digits so that cached points compare equal and the YAML stays readable.
double tidy(double v) {
  if (v == 0 || !std::isfinite(v)) return v;
  const double mag = std::pow(10.0, 5 - std::floor(std::log10(std::abs(v))));
  return std::round(v * mag) / mag;
}

}  // namespace

double initial_step(double x, double lo, double hi) {
  double s = x != 0 ? 0.5 * std::abs(x) : 1.0;
  if (std::isfinite(hi) && std::isfinite(lo) && hi > lo) s = std::min(s, 0.25 * (hi - lo));
  return s;
}

TuneOutcome coordinate_search(const std::vector<TuneParam>& params, const TuneBatch& eval, int passes,
                              int refinements) {
  TunePoint start;
  for (const auto& p : params) start[p.key] = p.start;
  TuneCache cache;
  return coordinate_search_from(params, start, eval, cache, passes, refinements);
}

TuneOutcome coordinate_search_from(const std::vector<TuneParam>& params, const TunePoint& start, const TuneBatch& eval,
                                   TuneCache& cache, int passes, int refinements) {
  TuneOutcome out;
  auto score_all = [&](const std::vector<TunePoint>& pts, const std::string& key) {
    std::vector<TunePoint> todo;
    for (const auto& p : pts)
      if (!cache.count(p) && std::find(todo.begin(), todo.end(), p) == todo.end()) todo.push_back(p);
    if (!todo.empty()) {
      const std::vector<double> s = eval(todo);
      for (std::size_t k = 0; k < todo.size(); ++k) {
        cache[todo[k]] = s.at(k);
        out.trace.push_back({key, todo[k], s.at(k)});
      }
    }
    std::vector<double> r;
    for (const auto& p : pts) r.push_back(cache.at(p));
    return r;
  };
  for (const auto& p : params) out.start[p.key] = tidy(std::clamp(start.at(p.key), p.lo, p.hi));
  out.start_score = score_all({out.start}, "")[0];
  out.best = out.start;
  out.best_score = out.start_score;
  for (int pass = 0; pass < passes; ++pass) {
    ++out.passes;
    bool changed = false;
    for (const auto& prm : params) {
      double x = out.best[prm.key];
      double step = initial_step(x, prm.lo, prm.hi);
      int halvings = 0, last_dir = 0, same_dir = 0;
      while (halvings <= refinements && step > 1e-9) {
        std::vector<TunePoint> cands;
        std::vector<int> dirs;
        for (int dir : {-1, +1}) {
          const double v = tidy(std::clamp(x + dir * step, prm.lo, prm.hi));
          if (v == x) continue;
          TunePoint p = out.best;
          p[prm.key] = v;
          cands.push_back(p);
          dirs.push_back(dir);
        }
        if (cands.empty()) break;
        const std::vector<double> s = score_all(cands, prm.key);
        std::size_t bi = 0;
        for (std::size_t k = 1; k < s.size(); ++k)
          if (s[k] > s[bi]) bi = k;
        if (s[bi] > out.best_score) {
          out.best = cands[bi];
          out.best_score = s[bi];
          x = out.best[prm.key];
          changed = true;
          same_dir = dirs[bi] == last_dir ? same_dir + 1 : 1;
          last_dir = dirs[bi];
          if (same_dir >= 2) step *= 2;  // keep going the same way, faster
        } else {
          step *= 0.5;
          ++halvings;
          same_dir = 0;
        }
      }
    }
    if (!changed) break;
  }
  return out;
}

std::vector<TunePoint> tune_starts(const std::vector<TuneParam>& params, int starts, std::uint64_t seed) {
  std::vector<TunePoint> out;
  Rng rng(seed);
  for (int k = 0; k < std::max(starts, 1); ++k) {
    TunePoint p;
    for (const auto& prm : params) {
      double v = prm.start;
      if (k > 0) {
        const double u = rng.uniform();
        v = prm.start > 0 ? prm.start * std::pow(4.0, 2.0 * u - 1.0) : prm.lo + 2.0 * u;
      }
      p[prm.key] = tidy(std::clamp(v, prm.lo, prm.hi));
    }
    out.push_back(p);
  }
  return out;
}

MultiStartOutcome multi_start_search(const std::vector<TuneParam>& params, const TuneBatch& eval, int starts,
                                     std::uint64_t seed, int passes, int refinements) {
  MultiStartOutcome out;
  TuneCache cache;
  bool first = true;
  for (const TunePoint& st : tune_starts(params, starts, seed)) {
    TuneOutcome r = coordinate_search_from(params, st, eval, cache, passes, refinements);
    out.starts.push_back({r.start, r.start_score, r.best, r.best_score, r.passes});
    if (first || r.best_score > out.best.best_score) {
      const TunePoint defaults = first ? r.start : out.best.start;
      const double defaults_score = first ? r.start_score : out.best.start_score;
      std::vector<TuneStep> trace = std::move(out.best.trace);
      trace.insert(trace.end(), r.trace.begin(), r.trace.end());
      out.best = std::move(r);
      out.best.start = defaults;  // the comparison a reader wants: defaults against the best found
      out.best.start_score = defaults_score;
      out.best.trace = std::move(trace);
    } else {
      out.best.trace.insert(out.best.trace.end(), r.trace.begin(), r.trace.end());
    }
    first = false;
  }
  out.points = cache.size();
  return out;
}

}  // namespace hw
