#include "safepath/study/analysis/verdict_robustness.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/study/report/markdown_table.hpp"

namespace safepath::study {

namespace {

const std::vector<std::string> kColumns{"claim", "reading", "headline", "verdict", "found"};
const char* const kSuffix = "_robustness.csv";

// Every claim's rows contiguous, with exactly one headline row among them.
void check_rows(const std::vector<ReadingVerdict>& rows, const std::string& where) {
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

std::string nocomma(std::string s) {
  std::replace(s.begin(), s.end(), ',', ';');
  return s;
}

}  // namespace

std::string percent_label(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g %%", 100 * fraction);
  return buf;
}

void write_robustness(const std::string& tables_dir, const std::string& study, const std::vector<ReadingVerdict>& rows) {
  const std::string path = tables_dir + "/" + study + kSuffix;
  check_rows(rows, path);
  io::CsvWriter csv(path, kColumns);
  for (const auto& r : rows)
    csv.row(nocomma(r.claim), nocomma(r.reading), r.headline ? "1" : "0", nocomma(r.verdict), nocomma(r.found));
  csv.commit();
}

std::vector<ReadingVerdict> read_robustness(const std::string& csv_path) {
  const io::TextTable t = io::read_text_csv(csv_path);
  std::vector<std::size_t> at;
  for (const auto& c : kColumns) at.push_back(t.column_index(c));
  std::vector<ReadingVerdict> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    if (r[at[2]] != "0" && r[at[2]] != "1")
      throw core::InputError(csv_path, "line " + std::to_string(i + 2) + " headline", "0 or 1");
    rows.push_back({r[at[0]], r[at[1]], r[at[2]] == "1", r[at[3]], r[at[4]]});
  }
  check_rows(rows, csv_path);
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

std::string readings_markdown(const std::vector<ReadingVerdict>& rows, const std::string& found) {
  std::ostringstream summaries;
  MarkdownTable table({"claim", "reading", "verdict", found});
  for (std::size_t i = 0; i < rows.size();) {
    std::size_t j = i;
    while (j < rows.size() && rows[j].claim == rows[i].claim) ++j;
    const std::vector<ReadingVerdict> claim(rows.begin() + static_cast<std::ptrdiff_t>(i),
                                            rows.begin() + static_cast<std::ptrdiff_t>(j));
    for (const auto& r : claim)
      table.row({r.claim, r.headline ? "**" + r.reading + "** (headline)" : r.reading, r.verdict,
                 r.found.empty() ? "–" : r.found});
    summaries << "- **" << claim.front().claim << "**: " << robustness_summary(claim) << "\n";
    i = j;
  }
  return table.str() + "\n" + summaries.str();
}

void write_field_readings(const std::string& tables_dir, const std::string& stem, const std::vector<ReadingVerdict>& rows) {
  const std::string path = tables_dir + "/" + stem + ".csv";
  check_rows(rows, path);
  io::CsvWriter csv(path, kColumns);
  for (const auto& r : rows)
    csv.row(nocomma(r.claim), nocomma(r.reading), r.headline ? "1" : "0", nocomma(r.verdict), nocomma(r.found));
  csv.commit();
  core::write_file_atomically(tables_dir + "/" + stem + ".md", readings_markdown(rows, "over fields under that reading"));
}

std::string robustness_markdown(const std::string& tables_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  std::error_code ec;
  for (fs::directory_iterator it(tables_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::string suffix = kSuffix;
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      files.push_back(it->path().string());
  }
  if (files.empty()) return "";
  std::sort(files.begin(), files.end());
  std::vector<ReadingVerdict> rows;
  for (const auto& f : files) {
    const std::vector<ReadingVerdict> more = read_robustness(f);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  return readings_markdown(rows, "this run under that reading (means over seeds)");
}

}  // namespace safepath::study
