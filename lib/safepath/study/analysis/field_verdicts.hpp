#pragma once
// Claims judged over fields (docs/design.md §4.7, "Verdicts over fields").
// Each claim's rule is judged in every field on its own: a family's
// realisation (one seed's rows, scenario/family.hpp) or a fixed field (a real
// field: its seeds' mean). The paper says where the rule should hold (the
// claim's fields) and where not (its exceptions); the rate at which it holds
// in the claim's fields gets a 95 % Clopper–Pearson interval, per family and
// overall, and the verdict over fields compares that interval with a
// decision boundary: "holds in most fields" when the whole interval lies
// above it, "does not hold" when below, "undecided" when it straddles it.
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "safepath/scenario/family.hpp"
#include "safepath/study/analysis/stats.hpp"

namespace safepath::study {

// The headline boundary: the rule holds in most fields of these kinds.
inline constexpr double kFieldBoundary = 0.5;
// The boundaries the verdict is also judged at (verdict robustness).
inline constexpr double kFieldBoundaries[] = {kFieldBoundary, 0.8};

inline const char* const kHoldsOverFields = "holds in most fields";
inline const char* const kFailsOverFields = "does not hold";
inline const char* const kUndecided = "undecided";

// Where the paper puts a field: among those its rule should hold in, or an exception.
enum class FieldRole { Claimed, Exception };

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
  Interval ci;  // 95 % Clopper–Pearson; [0, 1] with n = 0
};
Rate rate_of(std::size_t k, std::size_t n);

struct FieldVerdict {
  std::string claim;
  Rate claimed;                        // every claimed field
  Rate synthetic, real;                // the claimed family fields, the claimed fixed fields
  Rate exception;                      // the exception fields (n = 0: the claim states none here)
  std::map<std::string, Rate> by_scenario;  // each family and fixed field, claimed or exception
  std::vector<std::string> order;           // by_scenario's keys in first appearance
  std::string verdict;                      // at kFieldBoundary
  std::string verdict_strict;               // at the strict boundary (kFieldBoundaries[1])
  // The verdict over the claimed fields of the families that resolve their
  // features (sub-bin families left out), and whether that differs.
  std::string verdict_resolvable;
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

// "holds in most fields" / "does not hold" / "undecided" for a rate against `boundary`.
std::string verdict_over_fields(const Rate& r, double boundary = kFieldBoundary);

// One verdict per claim, in the order claims first appear in `outcomes`.
// `sub_bin` lists the family ids that hold sub-bin features on purpose.
std::vector<FieldVerdict> judge_over_fields(const std::vector<FieldOutcome>& outcomes,
                                            const std::vector<std::string>& sub_bin);

// "27 of 30 (76–98 %)".
std::string format_rate(const Rate& r);

// <tables_dir>/<stem>.md and .csv: each claim's verdict over fields with its
// rates, and <stem>_outcomes.csv: every field's outcome.
void write_field_verdicts(const std::string& tables_dir, const std::string& stem,
                          const std::vector<FieldOutcome>& outcomes, const std::vector<std::string>& sub_bin);

}  // namespace safepath::study
