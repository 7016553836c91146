#include "safepath/study/analysis/kernel_paired.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include "safepath/io/csv.hpp"
#include "safepath/core/text.hpp"
#include "safepath/scenario/family.hpp"

namespace safepath::study {

namespace {

using core::fixed;

template <class T>
void add_unique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

// Fields in order of first appearance, each with its values' running sums.
struct FieldSums {
  explicit FieldSums(FieldMode m) : mode(m) {}
  FieldMode mode;
  std::vector<std::string> order;
  std::map<std::string, std::string> scenario;
  std::map<std::string, std::set<std::uint64_t>> seeds;
  std::map<std::string, std::map<std::string, std::pair<double, std::size_t>>> sums;  // field -> kernel -> (sum, n)

  void add(const std::string& scenario_id, std::uint64_t seed, const std::string& kernel, double value) {
    const std::string f = scenario::field_label(scenario_id, seed, mode);
    if (!scenario.count(f)) order.push_back(f), scenario[f] = scenario_id;
    seeds[f].insert(seed);
    auto& s = sums[f][kernel];
    s.first += value, ++s.second;
  }
  std::vector<FieldValues> means() const {
    std::vector<FieldValues> out;
    for (const auto& f : order) {
      FieldValues v{f, scenario.at(f), seeds.at(f).size(), {}};
      for (const auto& [k, s] : sums.at(f)) v.by_kernel[k] = s.first / static_cast<double>(s.second);
      out.push_back(v);
    }
    return out;
  }
};

// One cell of the regret study under `setting`: each kernel's outcome.
using CellKey = std::tuple<std::string, std::uint64_t, int>;  // scenario, seed, turn
std::map<CellKey, std::map<std::string, Outcome>> outcome_cells(const std::vector<RegretRow>& rows,
                                                                const PlanSetting& s) {
  std::map<CellKey, std::map<std::string, Outcome>> cells;
  for (const auto& r : rows)
    if (r.alpha == s.alpha && r.planner == s.planner && r.phase == s.phase)
      if (const auto o = outcome_of(r)) cells[{r.scenario, r.seed, r.turn}][r.kernel] = *o;
  return cells;
}

// The scenarios in the order the rows first name them (the study's order),
// so fields keep it rather than the alphabet's.
std::vector<std::string> scenario_order(const std::vector<RegretRow>& rows) {
  std::vector<std::string> order;
  for (const auto& r : rows) add_unique(order, r.scenario);
  return order;
}

// Iterates the cells scenario by scenario in the rows' order, then by seed and turn.
template <class Visit>
void for_each_cell(const std::vector<RegretRow>& rows, const PlanSetting& setting, const Visit& visit) {
  const auto cells = outcome_cells(rows, setting);
  for (const auto& sc : scenario_order(rows))
    for (auto it = cells.lower_bound({sc, 0, std::numeric_limits<int>::min()});
         it != cells.end() && std::get<0>(it->first) == sc; ++it)
      visit(it->first, it->second);
}

// Ranks from 1 (lowest value) of the kernels that have a finite value; equal
// values share their mean rank.
std::map<std::string, double> ranks_within(const std::map<std::string, double>& values) {
  std::map<std::string, double> out;
  for (const auto& [k, v] : values) {
    if (!std::isfinite(v)) continue;
    double below = 0, same = 0;
    for (const auto& [j, w] : values)
      if (std::isfinite(w) && j != k) below += w < v, same += w == v;
    out[k] = below + 1 + 0.5 * same;
  }
  return out;
}

}  // namespace

std::string to_string(PairedQuantity q) { return q == PairedQuantity::FinalRmse ? "final_rmse" : "outcome"; }

std::vector<FieldValues> final_rmse_by_field(const std::vector<RmseRecord>& rows, FieldMode fields) {
  // The last recorded turn of each scenario × seed × kernel first.
  using Key = std::tuple<std::string, std::uint64_t, std::string>;
  std::vector<Key> order;
  std::map<Key, const RmseRecord*> last;
  for (const auto& r : rows) {
    const Key k{r.scenario, r.seed, r.kernel};
    auto& l = last[k];
    if (!l) order.push_back(k);
    if (!l || r.turn > l->turn) l = &r;
  }
  // Then fields in the order of the rows' scenarios and seeds.
  std::vector<std::string> scenarios;
  for (const auto& r : rows) add_unique(scenarios, r.scenario);
  std::stable_sort(order.begin(), order.end(), [&](const Key& a, const Key& b) {
    const auto ia = std::find(scenarios.begin(), scenarios.end(), std::get<0>(a)) - scenarios.begin();
    const auto ib = std::find(scenarios.begin(), scenarios.end(), std::get<0>(b)) - scenarios.begin();
    return std::make_pair(ia, std::get<1>(a)) < std::make_pair(ib, std::get<1>(b));
  });
  FieldSums sums(fields);
  for (const auto& k : order) sums.add(std::get<0>(k), std::get<1>(k), std::get<2>(k), last[k]->rmse);
  return sums.means();
}

std::vector<FieldValues> outcome_rank_by_field(const std::vector<RegretRow>& rows, const PlanSetting& setting,
                                               FieldMode fields) {
  FieldSums sums(fields);
  for_each_cell(rows, setting, [&](const CellKey& key, const std::map<std::string, Outcome>& kernels) {
    for (const auto& [k, o] : kernels) {
      double better = 0, same = 0;
      for (const auto& [j, p] : kernels)
        if (j != k) better += better_outcome(p, o), same += same_outcome(p, o);
      sums.add(std::get<0>(key), std::get<1>(key), k, better + 1 + 0.5 * same);
    }
  });
  return sums.means();
}

std::vector<FieldDifference> rmse_differences(const std::vector<FieldValues>& rmse, const std::string& candidate,
                                              const std::string& baseline) {
  std::vector<FieldDifference> out;
  for (const auto& f : rmse) {
    const auto c = f.by_kernel.find(candidate), b = f.by_kernel.find(baseline);
    if (c == f.by_kernel.end() || b == f.by_kernel.end() || !std::isfinite(c->second) || !std::isfinite(b->second))
      continue;
    out.push_back({f.field, f.scenario, f.seeds, c->second, b->second, c->second - b->second});
  }
  return out;
}

std::vector<FieldDifference> outcome_differences(const std::vector<RegretRow>& rows, const PlanSetting& setting,
                                                 const std::string& candidate, const std::string& baseline,
                                                 FieldMode fields) {
  // Per cell −1 (the candidate's plan better), 0 (equal outcomes) or +1;
  // integer sums, so a field whose cells balance is exactly 0.
  FieldSums sums(fields);
  for_each_cell(rows, setting, [&](const CellKey& key, const std::map<std::string, Outcome>& kernels) {
    const auto c = kernels.find(candidate), b = kernels.find(baseline);
    if (c == kernels.end() || b == kernels.end()) return;
    const double d = better_outcome(c->second, b->second) ? -1.0 : better_outcome(b->second, c->second) ? 1.0 : 0.0;
    sums.add(std::get<0>(key), std::get<1>(key), candidate, d);
  });
  std::vector<FieldDifference> out;
  for (const auto& f : sums.means()) {
    const double d = f.by_kernel.at(candidate);
    // The ranks in the pair: 1 = better, 2 = worse; they sum to 3.
    out.push_back({f.field, f.scenario, f.seeds, 1.5 + 0.5 * d, 1.5 - 0.5 * d, d});
  }
  return out;
}

PairedTest paired_test(PairedQuantity quantity, const std::string& baseline,
                       const std::vector<FieldDifference>& differences) {
  PairedTest t;
  t.quantity = quantity, t.baseline = baseline, t.fields = differences.size();
  std::vector<double> d;
  for (const auto& f : differences) {
    d.push_back(f.difference);
    t.better += f.difference < 0, t.equal += f.difference == 0, t.worse += f.difference > 0;
  }
  t.wilcoxon = wilcoxon_signed_rank(d);
  if (t.better + t.worse > 0) t.better_share = clopper_pearson(t.better, t.better + t.worse);
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> by;
  for (const auto& f : differences) {
    const std::string cluster = scenario::cluster_of(f.scenario);
    if (!by.count(cluster)) order.push_back(cluster);
    by[cluster].push_back(f.difference);
  }
  std::vector<double> means;
  for (const auto& c : order) means.push_back(mean_sd(by[c]).mean);
  t.clusters = means.size();
  t.by_cluster = wilcoxon_signed_rank(means);
  return t;
}

PairedComparison compare_paired(const std::vector<RmseRecord>& rmse, const std::vector<RegretRow>& regret,
                                const PlanSetting& setting, FieldMode fields) {
  PairedComparison pc;
  std::vector<std::string> kernels;
  for (const auto& r : rmse) add_unique(kernels, r.kernel);
  for (const auto& r : regret) add_unique(kernels, r.kernel);
  if (kernels.empty()) return pc;
  pc.candidate = kernels.front();
  pc.baselines.assign(kernels.begin() + 1, kernels.end());

  const std::vector<FieldValues> rmse_fields = final_rmse_by_field(rmse, fields);
  const std::vector<FieldValues> outcome_fields = outcome_rank_by_field(regret, setting, fields);
  for (const auto& k : kernels) pc.standings.push_back({k});
  const auto accumulate = [&](const std::vector<FieldValues>& by_field, double KernelStanding::*rank,
                              double KernelStanding::*value, std::size_t KernelStanding::*count) {
    std::map<std::string, std::vector<double>> ranks, values;
    for (const auto& f : by_field)
      for (const auto& [k, r] : ranks_within(f.by_kernel)) ranks[k].push_back(r), values[k].push_back(f.by_kernel.at(k));
    for (auto& s : pc.standings) {
      s.*rank = mean_sd(ranks[s.kernel]).mean;
      s.*value = mean_sd(values[s.kernel]).mean;
      s.*count = ranks[s.kernel].size();
    }
  };
  accumulate(rmse_fields, &KernelStanding::rmse_rank, &KernelStanding::rmse, &KernelStanding::rmse_fields);
  accumulate(outcome_fields, &KernelStanding::outcome_rank, &KernelStanding::outcome, &KernelStanding::outcome_fields);

  for (const auto& b : pc.baselines) {
    pc.tests.push_back(paired_test(PairedQuantity::FinalRmse, b, rmse_differences(rmse_fields, pc.candidate, b)));
    pc.tests.push_back(
        paired_test(PairedQuantity::Outcome, b, outcome_differences(regret, setting, pc.candidate, b, fields)));
  }
  // The best baseline on each quantity: the lowest mean over fields (the first in the run's order on a tie).
  const auto best = [&](double KernelStanding::*value) {
    const KernelStanding* b = nullptr;
    for (const auto& s : pc.standings)
      if (s.kernel != pc.candidate && std::isfinite(s.*value) && (!b || s.*value < b->*value)) b = &s;
    return b ? b->kernel : std::string();
  };
  pc.best_rmse_baseline = best(&KernelStanding::rmse);
  pc.best_outcome_baseline = best(&KernelStanding::outcome);
  if (!pc.best_rmse_baseline.empty())
    pc.rmse_vs_best = rmse_differences(rmse_fields, pc.candidate, pc.best_rmse_baseline);
  if (!pc.best_outcome_baseline.empty())
    pc.outcome_vs_best = outcome_differences(regret, setting, pc.candidate, pc.best_outcome_baseline, fields);
  return pc;
}

}  // namespace safepath::study
