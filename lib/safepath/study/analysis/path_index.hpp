#pragma once
// safepath: internal (the lookup the claims and the tables share over path_means(); not an API)
// The means of one data set (all seeds, or one seed's rows) by key, a
// metric's spread over seeds, and the rows split by seed.
#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/path_summary.hpp"

namespace safepath::study::path_index {

using Key = std::tuple<std::string, std::string, double, std::string>;  // scenario, planner, alpha, phase

// One data set's means (over all seeds, or one seed's rows) by key.
struct Index {
  std::map<Key, PathRecord> by_key;
  std::vector<std::string> scenarios, planners;
  std::vector<double> alphas;
  // The record if some seed solved it, else nullptr.
  const PathRecord* get(const std::string& s, const std::string& p, double a, const std::string& phase) const {
    auto it = by_key.find({s, p, a, phase});
    return it == by_key.end() || it->second.n == 0 ? nullptr : &it->second;
  }
  bool has_alpha(double a) const { return std::find(alphas.begin(), alphas.end(), a) != alphas.end(); }
  bool has_planner(const std::string& p) const { return std::find(planners.begin(), planners.end(), p) != planners.end(); }
};

inline Index index(const std::vector<PathRecord>& means) {
  Index ix;
  const auto add_once = [](auto& v, const auto& x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  };
  for (const auto& r : means) {
    ix.by_key[{r.scenario, r.planner, r.alpha, r.phase}] = r;
    add_once(ix.scenarios, r.scenario);
    add_once(ix.planners, r.planner);
    add_once(ix.alphas, r.alpha);
  }
  std::sort(ix.alphas.begin(), ix.alphas.end());
  return ix;
}

// A metric's spread over the solved seeds' values.
inline Spread spread(const std::vector<double>& v) {
  Spread s;
  if (v.empty()) return s;
  s.sd = mean_sd(v).sd;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

// The rows split by seed, seeds ascending.
inline std::map<std::uint64_t, std::vector<PathRow>> by_seed(const std::vector<PathRow>& rows) {
  std::map<std::uint64_t, std::vector<PathRow>> out;
  for (const auto& r : rows) out[r.seed].push_back(r);
  return out;
}

}  // namespace safepath::study::path_index
