#pragma once
// Claims judged over fields (docs/design.md §4.7, "Verdicts over fields").
// Each claim's rule is judged in every field on its own: a family's
// realisation (one seed's rows, scenario/family.hpp) or a fixed field (a real
// field, run once; under --fields fixed, its seeds' mean). The paper says where the rule should hold (the
// claim's fields) and where not (its exceptions). Fields of one family are
// not independent trials (they share the family's kind of seabed), so the
// rate over many fields gets a 95 % interval that counts the clusters
// (families, and each real raster: scenario::cluster_of) as the independent units: Korn and
// Graubard's, stats.hpp. Within one family the realisations are independent
// draws, so a family's own rate gets the Clopper–Pearson interval. A verdict
// compares the interval with a decision boundary, strictly: "holds in most
// fields" when the whole interval lies above it, "does not hold" when below,
// "undecided" when it straddles it, and "cannot be decided" when no outcome
// of those fields could move the interval past it.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "safepath/scenario/family.hpp"
#include "safepath/study/analysis/stats.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"

namespace safepath::study {

// The headline boundary: the rule holds in most fields of these kinds.
inline constexpr double kFieldBoundary = 0.5;
// The boundaries the verdict is also judged at (verdict robustness).
inline constexpr double kFieldBoundaries[] = {kFieldBoundary, 0.8};

inline const char* const kHoldsOverFields = "holds in most fields";
inline const char* const kFailsOverFields = "does not hold";
inline const char* const kUndecided = "undecided";
inline const char* const kCannotDecide = "cannot be decided";

// Where the paper puts a field: among those its rule should hold in, or an
// exception; or a field the rule cannot test (R1 where every kernel ties),
// counted and shown, never dropped.
enum class FieldRole { Claimed, Exception, Untested };

// One claim's rule in one field.
struct FieldOutcome {
  std::string claim;     // "K1"
  std::string scenario;  // the family id or the fixed field's id
  std::string field;     // field_label: "a#3", "volcano"
  FieldRole role = FieldRole::Claimed;
  bool holds = false;
};

struct Rate {
  std::size_t k = 0, n = 0;
  Interval ci;  // 95 %; [0, 1] with n = 0
  // The clusters counted as independent, each one's fields (empty: the n
  // fields are independent trials, and ci is Clopper–Pearson).
  std::vector<std::size_t> cluster_sizes;
  std::size_t clusters() const { return cluster_sizes.size(); }
};
// k of n independent trials: Clopper–Pearson.
Rate rate_of(std::size_t k, std::size_t n);
// The fields counted per cluster: Korn–Graubard (stats.hpp); from a single
// cluster, that cluster's own rate (rate_of: its fields are independent draws).
Rate clustered_rate_of(const std::vector<ClusterCount>& clusters);
// Whether some outcome of the same fields (in the same clusters) would put
// the interval wholly above or below `boundary`.
bool decidable(const Rate& r, double boundary);

// Outcomes tallied by cluster (scenario::cluster_of), in the order
// the clusters first appear.
class ClusterTally {
 public:
  void add(const std::string& cluster, bool holds);
  Rate rate() const;  // clustered_rate_of the tallies
  std::size_t n() const;
  std::vector<ClusterCount> counts() const;  // each cluster's k of n, in first appearance

 private:
  std::vector<std::string> order_;
  std::map<std::string, ClusterCount> counts_;
};

struct FieldVerdict {
  std::string claim;
  Rate claimed;                        // every claimed field, by cluster
  std::vector<ClusterCount> claimed_clusters;  // its clusters' k of n (interval_width_by_clusters)
  Rate synthetic, real;                // the claimed family fields, the claimed fixed fields, by cluster
  Rate exception;                      // the exception fields, by cluster (n = 0: the claim states none here)
  std::map<std::string, Rate> by_scenario;  // each family and fixed field, claimed or exception (independent trials)
  std::vector<std::string> order;           // by_scenario's keys in first appearance
  std::string verdict;                      // at kFieldBoundary
  std::string verdict_strict;               // at the strict boundary (kFieldBoundaries[1])
  // The verdict over the claimed fields of the families that resolve their
  // features (sub-bin families left out), and whether that differs.
  std::string verdict_resolvable;
  std::size_t untested = 0;  // fields the rule cannot test (FieldRole::Untested)
  // The claimed fields with every fixed field its own cluster: windows of one
  // raster counted as independent (scenario::cluster_of groups them).
  Rate windows;
  std::string verdict_windows;
  // The earlier reading, every claimed field an independent trial (pooled Clopper–Pearson).
  Rate pooled;
  std::string verdict_pooled;
};

// Rows (anything with .scenario and .seed) split by field
// (scenario::field_label), fields in the order they first appear.
template <class Row>
std::vector<std::pair<std::string, std::vector<Row>>> rows_by_field(const std::vector<Row>& rows,
                                                                    scenario::FieldMode fields) {
  std::vector<std::pair<std::string, std::vector<Row>>> out;
  std::map<std::string, std::size_t> at;
  for (const auto& r : rows) {
    const std::string field = scenario::field_label(r.scenario, r.seed, fields);
    auto [it, fresh] = at.emplace(field, out.size());
    if (fresh) out.push_back({field, {}});
    out[it->second].second.push_back(r);
  }
  return out;
}

// "holds in most fields" / "does not hold" / "undecided" / "cannot be
// decided with N fields (in C clusters)" for a rate against `boundary`.
std::string verdict_over_fields(const Rate& r, double boundary = kFieldBoundary);

// One verdict per claim, in the order claims first appear in `outcomes`.
// `sub_bin` lists the family ids that hold sub-bin features on purpose.
std::vector<FieldVerdict> judge_over_fields(const std::vector<FieldOutcome>& outcomes,
                                            const std::vector<std::string>& sub_bin);

// One claim's verdict over fields under one reading of its rule, from the
// fields' outcomes under that reading (sub-bin families kept): for
// write_field_readings (verdict_robustness.hpp). `found` is the claimed rate.
ReadingVerdict field_reading(const std::string& claim, const std::string& reading, bool headline,
                             const std::vector<FieldOutcome>& outcomes);

// What more clusters would buy: the expected width of the 95 % interval
// (clustered_rate_of) with C clusters drawn with replacement from `observed`,
// for each C of `sizes`, each the mean over `draws` draws from a generator
// seeded with `seed` (deterministic). Below the observed count it says what
// fewer clusters would have given; above it, what more clusters like these
// would.
struct WidthPoint {
  std::size_t clusters = 0;
  double mean_width = 0;
};
inline constexpr std::uint64_t kWidthSeed = 42;
inline constexpr std::size_t kWidthDraws = 100;
inline const std::vector<std::size_t> kWidthSizes = {2, 3, 4, 5, 6, 8, 10, 12, 15, 20, 25, 30, 40};
std::vector<WidthPoint> interval_width_by_clusters(const std::vector<ClusterCount>& observed,
                                                   const std::vector<std::size_t>& sizes = kWidthSizes,
                                                   std::size_t draws = kWidthDraws, std::uint64_t seed = kWidthSeed);

// "27 of 30 (76–98 %)", and for a clustered rate "27 of 30 in 9 clusters (61–96 %)".
std::string format_rate(const Rate& r);

}  // namespace safepath::study
