#include "safepath/study/report/claims_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/text.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "safepath/study/report/markdown_table.hpp"

namespace safepath::study {

namespace {

std::string format_p(double p) {
  if (!std::isfinite(p)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, p >= 0.001 ? "%.3f" : "%.1e", p);
  return buf;
}

// The seed columns as the tables show them ("–" where nothing was judged).
std::string seeds_holding_cell(const ClaimCheck& c) { return c.n_seeds ? count_of(c.seeds_holding, c.n_seeds) : "–"; }

std::string exception_cell(const ClaimCheck& c) {
  return c.has_exception && c.n_seeds ? count_of(c.exception_seeds, c.n_seeds) : "–";
}

std::string margin_cell(const ClaimCheck& c) { return format_margin(MeanSd{c.margin_mean, c.margin_sd, c.margin_n}); }

const char* const kSuffix = "_robustness.csv";

std::string nocomma(std::string s) {
  std::replace(s.begin(), s.end(), ',', ';');
  return s;
}

}  // namespace

void write_claims(const std::string& tables_dir, const std::string& stem, const std::vector<ClaimCheck>& claims) {
  // The suite's CSVs are unquoted, so cells must not hold commas.
  auto nocomma = [](std::string s) {
    std::replace(s.begin(), s.end(), ',', ';');
    return s;
  };
  io::CsvWriter csv(tables_dir + "/" + stem + ".csv",
                    {"claim", "paper", "found", "verdict", "seeds_holding", "exception", "margin", "sign_p"});
  std::ostringstream md;
  md << claims_preamble();
  MarkdownTable table({"claim", "the paper", "this run (means over seeds)", "verdict", "seeds holding", "exception",
                       "margin", "sign p"});
  for (const auto& c : claims) {
    csv.row(c.id, nocomma(c.paper), nocomma(c.found), nocomma(c.verdict), seeds_holding_cell(c), exception_cell(c),
            margin_cell(c), format_p(c.sign_p));
    table.row({c.id, c.paper, c.found.empty() ? "–" : c.found, c.verdict, seeds_holding_cell(c), exception_cell(c),
               margin_cell(c), format_p(c.sign_p)});
  }
  md << table.str();
  md << "\nMargins:\n";
  for (const auto& c : claims)
    if (!c.margin_definition.empty()) md << "- " << c.id << ": " << c.margin_definition << "\n";
  csv.commit();
  core::write_file_atomically(tables_dir + "/" + stem + ".md", md.str());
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

void write_robustness(const std::string& tables_dir, const std::string& study, const std::vector<ReadingVerdict>& rows) {
  const std::string path = tables_dir + "/" + study + kSuffix;
  check_readings(rows, path);
  io::CsvWriter csv(path, robustness_columns());
  for (const auto& r : rows)
    csv.row(nocomma(r.claim), nocomma(r.reading), r.headline ? "1" : "0", nocomma(r.verdict), nocomma(r.found));
  csv.commit();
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
  check_readings(rows, path);
  io::CsvWriter csv(path, robustness_columns());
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
