#include "safepath/study/report/claims_tables.hpp"
#include "safepath/study/run/nn_sensitivity.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "safepath/core/math.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "safepath/study/report/markdown_table.hpp"
#include <cstdio>

namespace safepath::study {
namespace {

const char* const kNn = "nn";

using RowKey = std::tuple<std::string, std::uint64_t, int>;  // scenario, seed, turn

std::set<RowKey> nn_keys(const std::vector<RmseRecord>& records) {
  std::set<RowKey> keys;
  for (const auto& r : records)
    if (r.kernel == kNn) keys.emplace(r.scenario, r.seed, r.turn);
  return keys;
}

std::string describe(const RowKey& k) {
  return "scenario " + std::get<0>(k) + " seed " + std::to_string(std::get<1>(k)) + " turn " +
         std::to_string(std::get<2>(k));
}

NnSensitivityRow row_for(const std::string& name, const std::vector<RmseRecord>& records) {
  NnSensitivityRow row;
  row.variant = name;
  for (const auto& c : check_kernel_claims(records))
    if (c.id == "K3") row.k3 = c;
  std::map<std::string, std::vector<KernelScore>> by_scenario;
  for (const auto& s : score_kernels(records)) {
    if (!by_scenario.count(s.scenario)) row.scenarios.push_back(s.scenario);
    by_scenario[s.scenario].push_back(s);
  }
  for (const auto& sc : row.scenarios) {
    const auto& v = by_scenario[sc];
    const auto nn = std::find_if(v.begin(), v.end(), [](const KernelScore& s) { return s.kernel == kNn; });
    row.nn_mean_rmse.push_back(nn == v.end() ? kNaN : nn->mean_rmse);
    int above = 0;
    if (nn != v.end())
      for (const auto& s : v) above += s.mean_rmse > nn->mean_rmse ? 1 : 0;
    row.kernels_above_nn.push_back(nn == v.end() ? -1 : above);
  }
  return row;
}

}  // namespace

std::vector<RmseRecord> with_nn_rows_of(const std::vector<RmseRecord>& main, const std::vector<RmseRecord>& variant,
                                        const std::string& variant_csv) {
  const std::set<RowKey> want = nn_keys(main), have = nn_keys(variant);
  if (want.empty()) throw core::InputError("main", "kernel nn", "nn rows in the main run's kernel_rmse.csv");
  for (const auto& k : want)
    if (!have.count(k))
      throw core::InputError(variant_csv, describe(k), "an nn row, as the main run has (the same scenarios, seeds and turns)");
  for (const auto& k : have)
    if (!want.count(k))
      throw core::InputError(variant_csv, describe(k), "no nn row: the main run has none there (the same scenarios, seeds and turns)");
  std::vector<RmseRecord> out;
  for (const auto& r : main)
    if (r.kernel != kNn) out.push_back(r);
  for (const auto& r : variant)
    if (r.kernel == kNn) out.push_back(r);
  return out;
}

std::vector<NnSensitivityRow> nn_sensitivity(const std::string& main_csv, const std::vector<NnVariant>& variants) {
  const std::vector<RmseRecord> main = read_kernel_rmse(main_csv);
  std::vector<NnSensitivityRow> rows{row_for("paper", main)};
  for (const auto& v : variants) {
    if (v.name.empty() || v.name.find_first_of(",|\n") != std::string::npos)
      throw core::InputError(v.rmse_csv, "variant name '" + v.name + "'", "a non-empty name without ',' or '|'");
    rows.push_back(row_for(v.name, with_nn_rows_of(main, read_kernel_rmse(v.rmse_csv), v.rmse_csv)));
  }
  return rows;
}

std::vector<ReadingVerdict> nn_field_readings(const std::string& main_csv, const std::vector<NnVariant>& variants,
                                              scenario::FieldMode fields) {
  const std::vector<RmseRecord> main = read_kernel_rmse(main_csv);
  std::vector<ReadingVerdict> out;
  const auto add = [&](const std::string& name, const std::vector<RmseRecord>& records) {
    std::vector<FieldOutcome> k3;
    for (const auto& o : kernel_field_outcomes(records, fields))
      if (o.claim == "K3") k3.push_back(o);
    out.push_back(field_reading("K3", "nn " + name, name == "paper", k3));
  };
  add("paper", main);
  for (const auto& v : variants) add(v.name, with_nn_rows_of(main, read_kernel_rmse(v.rmse_csv), v.rmse_csv));
  return out;
}

void write_nn_sensitivity(const std::string& main_csv, const std::vector<NnVariant>& variants,
                          const std::string& tables_dir, scenario::FieldMode fields) {
  write_field_readings(tables_dir, "nn_fields_readings", nn_field_readings(main_csv, variants, fields));
  const std::vector<NnSensitivityRow> rows = nn_sensitivity(main_csv, variants);
  const std::vector<std::string>& scenarios = rows.front().scenarios;
  std::vector<std::string> header{"variant", "k3_verdict", "k3_found", "seeds_holding", "margin_mean", "margin_sd"};
  for (const auto& s : scenarios) header.push_back("nn_mean_rmse_" + s);
  for (const auto& s : scenarios) header.push_back("kernels_above_nn_" + s);
  io::CsvWriter csv(tables_dir + "/nn_sensitivity.csv", header);
  std::ostringstream md;
  md << "Claim K3 (" << rows.front().k3.paper << ") with nn's rows from each variant's run and every other "
        "kernel's from the main run (docs/design.md §4.3, nn). Per scenario: nn's mean RMSE over recorded turns "
        "(means over seeds) and, in brackets, how many kernels have a higher one (0: nn is worst).\n\n";
  std::vector<std::string> md_header{"variant", "K3 verdict", "found", "seeds holding"};
  md_header.insert(md_header.end(), scenarios.begin(), scenarios.end());
  MarkdownTable table(md_header);
  for (const auto& r : rows) {
    // The suite's CSVs are unquoted, so cells hold no commas (as claims.cpp's).
    std::string found = r.k3.found;
    std::replace(found.begin(), found.end(), ',', ';');
    std::vector<std::string> cells{r.variant, r.k3.verdict, found,
                                   count_of(r.k3.seeds_holding, r.k3.n_seeds),
                                   io::format_number(r.k3.margin_mean), io::format_number(r.k3.margin_sd)};
    std::vector<std::string> md_cells{r.variant, r.k3.verdict, r.k3.found, count_of(r.k3.seeds_holding, r.k3.n_seeds)};
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      // Variants come from the main run's records, so their scenarios are its own.
      const double m = i < r.nn_mean_rmse.size() ? r.nn_mean_rmse[i] : kNaN;
      const int above = i < r.kernels_above_nn.size() ? r.kernels_above_nn[i] : -1;
      cells.push_back(io::format_number(m));
      char buf[48];
      std::snprintf(buf, sizeof buf, "%.4f (%d)", m, above);
      md_cells.push_back(buf);
    }
    for (std::size_t i = 0; i < scenarios.size(); ++i)
      cells.push_back(std::to_string(i < r.kernels_above_nn.size() ? r.kernels_above_nn[i] : -1));
    csv.write_row(cells);
    table.row(md_cells);
  }
  csv.commit();
  md << table.str();
  core::write_file_atomically(tables_dir + "/nn_sensitivity.md", md.str());
}

}  // namespace safepath::study
