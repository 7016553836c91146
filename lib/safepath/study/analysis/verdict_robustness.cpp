#include "safepath/study/analysis/verdict_robustness.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"

namespace safepath::study {

const std::vector<std::string>& robustness_columns() {
  static const std::vector<std::string> columns{"claim", "reading", "headline", "verdict", "found"};
  return columns;
}

void check_readings(const std::vector<ReadingVerdict>& rows, const std::string& where) {
  std::set<std::string> done;
  for (std::size_t i = 0; i < rows.size();) {
    const std::string& id = rows[i].claim;
    if (id.empty()) throw core::InputError(where, "row " + std::to_string(i + 1), "a claim id");
    if (!done.insert(id).second) throw core::InputError(where, "claim " + id, "its readings in one run of rows");
    std::size_t headlines = 0;
    for (; i < rows.size() && rows[i].claim == id; ++i) headlines += rows[i].headline;
    if (headlines != 1)
      throw core::InputError(where, "claim " + id, "exactly one headline reading, found " + std::to_string(headlines));
  }
}

std::string percent_label(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g %%", 100 * fraction);
  return buf;
}

std::vector<ReadingVerdict> read_robustness(const std::string& csv_path) {
  const io::TextTable t = io::read_text_csv(csv_path);
  std::vector<std::size_t> at;
  for (const auto& c : robustness_columns()) at.push_back(t.column_index(c));
  std::vector<ReadingVerdict> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    if (r[at[2]] != "0" && r[at[2]] != "1")
      throw core::InputError(csv_path, "line " + std::to_string(i + 2) + " headline", "0 or 1");
    rows.push_back({r[at[0]], r[at[1]], r[at[2]] == "1", r[at[3]], r[at[4]]});
  }
  check_readings(rows, csv_path);
  return rows;
}

std::string robustness_summary(const std::vector<ReadingVerdict>& one_claim) {
  // Verdicts in order of first appearance, each with the readings giving it.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const auto& r : one_claim) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == r.verdict; });
    if (it == groups.end()) it = groups.insert(groups.end(), {r.verdict, {}});
    it->second.push_back(r.reading + (r.headline && one_claim.size() > 1 ? " (headline)" : ""));
  }
  if (groups.size() == 1) return "robust: " + groups.front().first + " under every reading";
  std::string s = "depends on the reading: ";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    s += (i ? "; " : "") + groups[i].first + " under ";
    for (std::size_t j = 0; j < groups[i].second.size(); ++j) s += (j ? ", " : "") + groups[i].second[j];
  }
  return s;
}

}  // namespace safepath::study
