#include "safepath/study/analysis/field_verdicts.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"

namespace safepath::study {

Rate rate_of(std::size_t k, std::size_t n) {
  Rate r;
  r.k = k, r.n = n;
  if (n > 0) r.ci = clopper_pearson(k, n);
  return r;
}

Rate clustered_rate_of(const std::vector<ClusterCount>& clusters) {
  Rate r;
  for (const ClusterCount& c : clusters)
    if (c.n > 0) r.k += c.k, r.n += c.n, r.cluster_sizes.push_back(c.n);
  // One cluster is one family's (or one field's) own rate: its fields are
  // independent draws of it, so its interval is theirs (Clopper–Pearson).
  if (r.clusters() < 2) return rate_of(r.k, r.n);
  r.ci = korn_graubard(clusters).ci;
  return r;
}

bool decidable(const Rate& r, double boundary) {
  if (r.n == 0) return false;
  if (r.cluster_sizes.empty())
    return clopper_pearson(r.n, r.n).lower > boundary || clopper_pearson(0, r.n).upper < boundary;
  std::vector<ClusterCount> best, worst;
  for (std::size_t n : r.cluster_sizes) best.push_back({n, n}), worst.push_back({0, n});
  return korn_graubard(best).ci.lower > boundary || korn_graubard(worst).ci.upper < boundary;
}

void ClusterTally::add(const std::string& cluster, bool holds) {
  auto [it, fresh] = counts_.emplace(cluster, ClusterCount{});
  if (fresh) order_.push_back(cluster);
  it->second.k += holds, ++it->second.n;
}

Rate ClusterTally::rate() const { return clustered_rate_of(counts()); }

std::vector<ClusterCount> ClusterTally::counts() const {
  std::vector<ClusterCount> c;
  for (const auto& name : order_) c.push_back(counts_.at(name));
  return c;
}

std::vector<WidthPoint> interval_width_by_clusters(const std::vector<ClusterCount>& observed,
                                                   const std::vector<std::size_t>& sizes, std::size_t draws,
                                                   std::uint64_t seed) {
  std::vector<ClusterCount> pool;
  for (const ClusterCount& c : observed)
    if (c.n > 0) pool.push_back(c);
  std::vector<WidthPoint> out;
  if (pool.empty() || draws == 0) return out;
  std::mt19937_64 rng(seed);  // its output is fixed by the standard; the index below is ours
  for (std::size_t size : sizes) {
    double sum = 0;
    std::vector<ClusterCount> drawn(size);
    for (std::size_t d = 0; d < draws; ++d) {
      for (auto& c : drawn) c = pool[static_cast<std::size_t>(rng() % pool.size())];
      const Rate r = clustered_rate_of(drawn);
      sum += r.ci.upper - r.ci.lower;
    }
    out.push_back({size, sum / static_cast<double>(draws)});
  }
  return out;
}

std::size_t ClusterTally::n() const {
  std::size_t n = 0;
  for (const auto& [name, c] : counts_) n += c.n;
  return n;
}

std::string verdict_over_fields(const Rate& r, double boundary) {
  if (r.n == 0) return "not tested: no field the claim covers";
  if (r.ci.lower > boundary) return kHoldsOverFields;
  if (r.ci.upper < boundary) return kFailsOverFields;
  if (!decidable(r, boundary)) {
    std::string why = std::string(kCannotDecide) + " with " + std::to_string(r.n) + (r.n == 1 ? " field" : " fields");
    if (!r.cluster_sizes.empty())
      why += " in " + std::to_string(r.clusters()) + (r.clusters() == 1 ? " cluster" : " clusters");
    return why;
  }
  return kUndecided;
}

std::string format_rate(const Rate& r) {
  if (r.n == 0) return "–";
  std::ostringstream s;
  s << r.k << " of " << r.n;
  if (!r.cluster_sizes.empty()) s << " in " << r.clusters() << (r.clusters() == 1 ? " cluster" : " clusters");
  s << " (" << std::lround(100 * r.ci.lower) << "–" << std::lround(100 * r.ci.upper) << " %)";
  return s.str();
}

namespace {

struct Counts {
  std::size_t k = 0, n = 0;
  void add(bool holds) { k += holds, ++n; }
};

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

std::vector<FieldVerdict> judge_over_fields(const std::vector<FieldOutcome>& outcomes,
                                            const std::vector<std::string>& sub_bin) {
  std::vector<std::string> claims;
  for (const auto& o : outcomes)
    if (!contains(claims, o.claim)) claims.push_back(o.claim);
  std::vector<FieldVerdict> out;
  for (const auto& claim : claims) {
    ClusterTally claimed, synthetic, real, exception, resolvable, windows;
    Counts pooled;
    std::map<std::string, Counts> by;
    FieldVerdict v;
    v.claim = claim;
    for (const auto& o : outcomes) {
      if (o.claim != claim) continue;
      if (o.role == FieldRole::Untested) {
        ++v.untested;
        continue;
      }
      if (!by.count(o.scenario)) v.order.push_back(o.scenario);
      by[o.scenario].add(o.holds);
      const bool family = scenario::is_family(o.scenario);  // synthetic, under either --fields mode
      const std::string cluster = scenario::cluster_of(o.scenario);
      if (o.role == FieldRole::Exception) {
        exception.add(cluster, o.holds);
        continue;
      }
      claimed.add(cluster, o.holds);
      windows.add(o.scenario, o.holds);
      pooled.add(o.holds);
      (family ? synthetic : real).add(cluster, o.holds);
      if (!(family && contains(sub_bin, o.scenario))) resolvable.add(cluster, o.holds);
    }
    v.claimed = claimed.rate();
    v.claimed_clusters = claimed.counts();
    v.synthetic = synthetic.rate();
    v.real = real.rate();
    v.exception = exception.rate();
    for (const auto& [s, c] : by) v.by_scenario[s] = rate_of(c.k, c.n);
    v.verdict = verdict_over_fields(v.claimed, kFieldBoundaries[0]);
    v.verdict_strict = verdict_over_fields(v.claimed, kFieldBoundaries[1]);
    v.verdict_resolvable = verdict_over_fields(resolvable.rate(), kFieldBoundaries[0]);
    v.windows = windows.rate();
    v.verdict_windows = verdict_over_fields(v.windows, kFieldBoundaries[0]);
    v.pooled = rate_of(pooled.k, pooled.n);
    v.verdict_pooled = verdict_over_fields(v.pooled, kFieldBoundaries[0]);
    out.push_back(v);
  }
  return out;
}

ReadingVerdict field_reading(const std::string& claim, const std::string& reading, bool headline,
                             const std::vector<FieldOutcome>& outcomes) {
  std::vector<FieldOutcome> mine;
  for (const auto& o : outcomes)
    if (o.claim == claim) mine.push_back(o);
  const std::vector<FieldVerdict> v = judge_over_fields(mine, {});
  if (v.empty()) return {claim, reading, headline, verdict_over_fields(Rate{}), ""};
  return {claim, reading, headline, v.front().verdict, format_rate(v.front().claimed)};
}

}  // namespace safepath::study
