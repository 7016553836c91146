#include "safepath/study/analysis/field_verdicts.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/study/report/markdown_table.hpp"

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

void write_field_verdicts(const std::string& tables_dir, const std::string& stem,
                          const std::vector<FieldOutcome>& outcomes, const std::vector<std::string>& sub_bin,
                          const std::map<std::string, std::string>& labels) {
  const std::vector<FieldVerdict> verdicts = judge_over_fields(outcomes, sub_bin);
  io::CsvWriter detail(tables_dir + "/" + stem + "_outcomes.csv", {"claim", "scenario", "field", "role", "holds"});
  for (const auto& o : outcomes)
    detail.row(o.claim, o.scenario, o.field,
               o.role == FieldRole::Claimed ? "claimed" : o.role == FieldRole::Exception ? "exception" : "untested",
               o.holds ? 1 : 0);
  detail.commit();

  io::CsvWriter widths(tables_dir + "/" + stem + "_widths.csv", {"claim", "kind", "clusters", "width"});
  for (const auto& v : verdicts) {
    if (v.claimed.clusters() < 2) continue;  // one cluster's rate is Clopper–Pearson's: no clusters to add
    for (const WidthPoint& w : interval_width_by_clusters(v.claimed_clusters))
      widths.row(v.claim, "resampled", static_cast<unsigned long>(w.clusters), w.mean_width);
    widths.row(v.claim, "observed", static_cast<unsigned long>(v.claimed.clusters()), v.claimed.ci.upper - v.claimed.ci.lower);
  }
  widths.commit();

  // New columns at the end, so readers by position keep working.
  io::CsvWriter csv(tables_dir + "/" + stem + ".csv",
                    {"claim", "verdict", "k", "n", "ci_lower", "ci_upper", "synthetic_k", "synthetic_n", "real_k",
                     "real_n", "exception_k", "exception_n", "verdict_strict", "verdict_resolvable", "clusters",
                     "verdict_pooled", "pooled_ci_lower", "pooled_ci_upper", "untested", "verdict_windows",
                     "windows_clusters", "windows_ci_lower", "windows_ci_upper"});
  std::ostringstream strict;  // the boundary as the stream prints a double ("0.8")
  strict << "at " << kFieldBoundaries[1];
  MarkdownTable md({"claim", "verdict over fields", "holds in (95 % CI, by cluster)", "synthetic fields", "real fields",
                    "exception fields", "per family (95 % CI) or real field (holds: yes or no)", strict.str(), "without sub-bin families",
                    "windows of one raster as independent clusters", "fields as independent trials", "untested fields"});
  for (const auto& v : verdicts) {
    csv.row(v.claim, v.verdict, static_cast<unsigned long>(v.claimed.k), static_cast<unsigned long>(v.claimed.n),
            v.claimed.ci.lower, v.claimed.ci.upper, static_cast<unsigned long>(v.synthetic.k),
            static_cast<unsigned long>(v.synthetic.n), static_cast<unsigned long>(v.real.k),
            static_cast<unsigned long>(v.real.n), static_cast<unsigned long>(v.exception.k),
            static_cast<unsigned long>(v.exception.n), v.verdict_strict, v.verdict_resolvable,
            static_cast<unsigned long>(v.claimed.clusters()), v.verdict_pooled, v.pooled.ci.lower, v.pooled.ci.upper,
            static_cast<unsigned long>(v.untested), v.verdict_windows, static_cast<unsigned long>(v.windows.clusters()),
            v.windows.ci.lower, v.windows.ci.upper);
    // A family's rate with its interval; a fixed field, one outcome, as yes or no.
    std::string per;
    for (const auto& s : v.order) {
      const Rate& r = v.by_scenario.at(s);
      per += per.empty() ? "" : ", ";
      if (!scenario::is_family(s) && r.n == 1) {
        per += s + (r.k ? " yes" : " no");
        continue;
      }
      per += s + " " + std::to_string(r.k) + "/" + std::to_string(r.n) + " (" +
             std::to_string(std::lround(100 * r.ci.lower)) + "–" + std::to_string(std::lround(100 * r.ci.upper)) +
             " %" + (decidable(r, kFieldBoundaries[0]) ? "" : ", cannot be decided alone") + ")";
    }
    auto mark = [&](const std::string& other) { return other == v.verdict ? std::string("same") : "**" + other + "**"; };
    const auto label = labels.find(v.claim);
    md.row({label == labels.end() ? v.claim : v.claim + " (" + label->second + ")", v.verdict, format_rate(v.claimed), format_rate(v.synthetic), format_rate(v.real),
            format_rate(v.exception), per, mark(v.verdict_strict), mark(v.verdict_resolvable),
            mark(v.verdict_windows) + " (" + format_rate(v.windows) + ")",
            mark(v.verdict_pooled) + " (" + format_rate(v.pooled) + ")", std::to_string(v.untested)});
  }
  csv.commit();
  core::write_file_atomically(tables_dir + "/" + stem + ".md", md.str());
}

}  // namespace safepath::study
