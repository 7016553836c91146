#include "safepath/study/report/claims_tables.hpp"
#include "safepath/study/report/kernel_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/core/text.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/study/analysis/kernel_paired.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/report/markdown_table.hpp"
#include "safepath/study/schema/kernel_rmse.hpp"

namespace safepath::study {

namespace {

using core::fixed;

std::string format_p(const WilcoxonResult& w) {
  char buf[48];
  std::snprintf(buf, sizeof buf, w.p >= 0.001 ? "%.3f" : "%.1e", w.p);
  return std::string(buf) + (w.n == 0 ? "" : w.exact ? " (exact)" : " (normal)");
}

std::string format_difference(PairedQuantity q, double d) {
  if (!std::isfinite(d)) return "–";
  if (q == PairedQuantity::Outcome) return fixed(d, 2);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", d);
  return buf;
}

const char* kTestHeader[] = {"candidate", "baseline", "quantity", "fields", "better", "equal", "worse",
                             "better_share_lower", "better_share_upper", "n", "zeros", "w_plus", "w_minus", "p",
                             "exact", "z", "rank_biserial", "median_difference", "hodges_lehmann", "clusters",
                             "p_by_cluster"};

const char* kFieldHeader[] = {"quantity", "candidate", "baseline", "field", "scenario", "seeds",
                              "candidate_value", "baseline_value", "difference"};

template <std::size_t N>
std::vector<std::string> header(const char* const (&names)[N]) {
  return std::vector<std::string>(names, names + N);
}

}  // namespace

void write_kernel_summary(const std::string& rmse_csv, const std::string& summary_csv) {
  const auto records = read_kernel_rmse(rmse_csv);
  struct Acc {
    double sum = 0, lo = kInf, hi = -lo;
    int n = 0;
  };
  // Keyed by first appearance so the summary keeps the study's order.
  std::vector<std::tuple<std::string, std::string, int>> order;
  std::map<std::tuple<std::string, std::string, int>, Acc> acc;
  for (const auto& r : records) {
    const auto key = std::make_tuple(r.scenario, r.kernel, r.turn);
    if (!acc.count(key)) order.push_back(key);
    Acc& a = acc[key];
    a.sum += r.rmse, a.lo = std::min(a.lo, r.rmse), a.hi = std::max(a.hi, r.rmse), ++a.n;
  }
  io::CsvWriter out(summary_csv, {"scenario", "kernel", "turn", "n_seeds", "rmse_mean", "rmse_min", "rmse_max"});
  for (const auto& key : order) {
    const Acc& a = acc[key];
    out.row(std::get<0>(key), std::get<1>(key), std::get<2>(key), a.n, a.sum / a.n, a.lo, a.hi);
  }
  out.commit();
}

void write_kernel_tables(const std::string& rmse_csv, const std::string& tables_dir, scenario::FieldMode fields) {
  const auto records = read_kernel_rmse(rmse_csv);
  const auto scores = score_kernels(records);
  const std::vector<std::string> kernels = kernels_of(scores);

  io::CsvWriter csv(tables_dir + "/kernel_ranking.csv", {"scenario", "kernel", "final_rmse", "mean_rmse", "rank_mean",
                                                         "early_drop", "n_seeds", "final_rmse_sd", "mean_rmse_sd"});
  std::ostringstream md;
  md << "Mean RMSE over all recorded turns / final RMSE, per scenario (lower is better; **bold**: best mean "
        "in the scenario; means over seeds, the mean RMSE ± its sd over seeds when there are several).\n\n";
  std::vector<std::string> header{"scenario"};
  header.insert(header.end(), kernels.begin(), kernels.end());
  MarkdownTable table(header);
  for (const auto& [sc, v] : rank_by_scenario(scores)) {
    std::vector<std::string> cells{sc};
    for (const auto& k : kernels) {
      const auto s = std::find_if(v.begin(), v.end(), [&](const KernelScore& x) { return x.kernel == k; });
      if (s == v.end()) {
        cells.push_back("–");
        continue;
      }
      const bool top = s == v.begin();
      const std::string mean = format_mean_sd(MeanSd{s->mean_rmse, s->mean_rmse_sd, static_cast<std::size_t>(s->n_seeds)}, 4);
      cells.push_back((top ? "**" + mean + "**" : mean) + " / " + core::fixed(s->final_rmse, 4));
    }
    table.row(cells);
    for (std::size_t rank = 0; rank < v.size(); ++rank)
      csv.row(sc, v[rank].kernel, v[rank].final_rmse, v[rank].mean_rmse, static_cast<int>(rank + 1), v[rank].early_drop,
              v[rank].n_seeds, v[rank].final_rmse_sd, v[rank].mean_rmse_sd);
  }
  csv.commit();
  md << table.str();
  core::write_file_atomically(tables_dir + "/kernel_ranking.md", md.str());

  write_claims(tables_dir, "kernel_claims", check_kernel_claims(records));
  write_field_verdicts(tables_dir, "kernel_fields", kernel_field_outcomes(records, fields), scenario::sub_bin_families());
  write_field_readings(tables_dir, "kernel_fields_readings", kernel_field_readings(records, fields));
  write_robustness(tables_dir, "kernel", kernel_robustness(records));
}

namespace {

// kernel_paired.csv (every test) and kernel_paired_fields.csv (the candidate's
// per-field differences against the best baselines).
void write_paired_csvs(const PairedComparison& pc, const std::string& data_dir, const std::string& tables_dir) {
  io::CsvWriter tests(tables_dir + "/kernel_paired.csv", header(kTestHeader));
  for (const auto& t : pc.tests) {
    const WilcoxonResult& w = t.wilcoxon;
    tests.row(pc.candidate, t.baseline, to_string(t.quantity), t.fields, t.better, t.equal, t.worse,
              t.better_share.lower, t.better_share.upper, w.n, w.zeros, w.w_plus, w.w_minus, w.p, w.exact ? 1 : 0,
              w.z, w.rank_biserial, w.median, w.hodges_lehmann, t.clusters, t.by_cluster.p);
  }
  io::CsvWriter per_field(data_dir + "/kernel_paired_fields.csv", header(kFieldHeader));
  for (const auto& [q, baseline, diffs] :
       {std::make_tuple(PairedQuantity::FinalRmse, pc.best_rmse_baseline, &pc.rmse_vs_best),
        std::make_tuple(PairedQuantity::Outcome, pc.best_outcome_baseline, &pc.outcome_vs_best)})
    for (const auto& f : *diffs)
      per_field.row(to_string(q), pc.candidate, baseline, f.field, f.scenario, f.seeds, f.candidate, f.baseline,
                 f.difference);
  tests.commit();
  per_field.commit();
}

// Why there is no paired comparison: one kernel only.
std::string no_baseline_markdown(const PairedComparison& pc) {
  std::ostringstream md;
  md << "No baseline: this run has " << (pc.candidate.empty() ? "no kernel" : "one kernel, " + pc.candidate)
     << ". The paired comparison takes the first kernel of --kernels as the candidate and every other as a "
        "baseline, so it needs at least two (--kernels candidate,baseline,...).\n";
  return md.str();
}

// The tests against each baseline, with what they count and assume.
std::string paired_tests_markdown(const PairedComparison& pc, const PlanSetting& setting, FieldMode fields,
                                  bool have_rmse) {
  std::ostringstream md;
  md << "The candidate is the first kernel of --kernels, " << pc.candidate << "; every other is a baseline. A field is "
        "one realisation of a scenario family (a#1, a#2, ...: study seed k runs on realisation k) or one fixed field "
        "(run once, at the first seed; under --fields fixed, its seeds averaged)"
     << (fields == FieldMode::Fixed ? "; this run has --fields fixed, so each family is one fixed field too" : "")
     << ". Per field two quantities, both lower-is-better: the **final RMSE** (at the last "
        "recorded turn) and the **outcome** of the plans (A\\*, α = "
     << io::format_number(setting.alpha) << ", " << setting.phase
     << "), compared with the baseline's cell by cell, safety first as above but in the pair alone: −1 where the "
        "candidate's plan is the better, +1 where the baseline's, 0 where the outcomes are equal, averaged over the "
        "field's checkpoints (and seeds). Differences are candidate − baseline, so a negative one favours the "
        "candidate. *better / equal / worse* count fields; the share of the unequal fields that favour the candidate "
        "has a Clopper–Pearson 95 % interval. The test is Wilcoxon's signed-rank test over fields (two-sided; fields "
        "with a zero difference are dropped; exact up to 50 unequal fields, else the normal approximation with tie "
        "and continuity corrections); r = (W+ − W−)/(W+ + W−) is the matched-pairs rank-biserial correlation, from −1 "
        "(the candidate better on every field) to +1 (worse on every field). p is per comparison, not adjusted for "
        "the number of baselines (with B baselines, p < 0.05/B keeps the family-wise error at 5 %). Fields of one "
        "family are not independent trials (they share its kind of seabed), so *p by cluster* is the same test on "
        "each cluster's mean difference, a family's fields or a real raster's (docs/design.md §4.7): the p to "
        "read where fields cluster.\n\n";
  if (!have_rmse) md << "No kernel_rmse.csv beside kernel_regret.csv: the final RMSE is not compared.\n\n";
  MarkdownTable comparisons({"baseline", "quantity", "fields", "better / equal / worse", "candidate better (95 % CI)", "W+",
                       "W−", "p", "r", "median difference", "p by cluster (clusters)"});
  for (const auto& t : pc.tests) {
    if (t.quantity == PairedQuantity::FinalRmse && !have_rmse) continue;
    const WilcoxonResult& w = t.wilcoxon;
    const std::size_t decided = t.better + t.worse;
    comparisons.row({t.baseline, t.quantity == PairedQuantity::FinalRmse ? "final RMSE" : "outcome", std::to_string(t.fields),
               std::to_string(t.better) + " / " + std::to_string(t.equal) + " / " + std::to_string(t.worse),
               decided ? as_percent(static_cast<double>(t.better) / static_cast<double>(decided), 1) + " [" +
                             as_percent(t.better_share.lower, 1) + ", " + as_percent(t.better_share.upper, 1) + "]"
                       : "–",
               io::format_number(w.w_plus), io::format_number(w.w_minus), t.fields ? format_p(w) : "–",
               fixed(w.rank_biserial, 2), format_difference(t.quantity, w.median),
               t.clusters ? format_p(t.by_cluster) + " (" + std::to_string(t.clusters) + ")" : "–"});
  }
  md << comparisons.str();
  md << "\nBest baseline (lowest mean over fields): on final RMSE "
     << (pc.best_rmse_baseline.empty() ? "–" : pc.best_rmse_baseline) << ", on outcome "
     << (pc.best_outcome_baseline.empty() ? "–" : pc.best_outcome_baseline)
     << " (mean outcome rank). The candidate's per-field differences against them are in "
        "data/kernel_paired_fields.csv and, from make compare-kernels, figures/paired.png.\n\n";
  return md.str();
}

// Every kernel ranked within each field, safety first, averaged over fields.
std::string kernel_ranks_markdown(const PairedComparison& pc) {
  std::ostringstream md;
  // Every kernel ranked within each field, safety first.
  std::vector<KernelStanding> st = pc.standings;
  std::stable_sort(st.begin(), st.end(), [](const KernelStanding& a, const KernelStanding& b) {
    const auto key = [](const KernelStanding& s) {
      return std::make_tuple(std::isfinite(s.outcome_rank) ? s.outcome_rank : 1e300,
                             std::isfinite(s.rmse_rank) ? s.rmse_rank : 1e300);
    };
    return key(a) < key(b);
  });
  md << "### Every kernel ranked within each field, averaged over fields\n\n"
        "Within each field the kernels are ranked (1 = best; ties share their mean rank) on their mean outcome rank "
        "among all kernels over the field's cells, and on their final RMSE; the table gives the mean of those ranks "
        "over fields, sorted safety first, beside the means of the values themselves.\n\n";
  MarkdownTable ranks({"kernel", "mean rank by outcome", "mean outcome rank in a cell", "mean rank by final RMSE",
                       "mean final RMSE", "fields"});
  for (const auto& s : st)
    ranks.row({s.kernel + (s.kernel == pc.candidate ? " (candidate)" : ""), fixed(s.outcome_rank, 2),
               fixed(s.outcome, 2), fixed(s.rmse_rank, 2), fixed(s.rmse, 4),
               std::to_string(std::max(s.outcome_fields, s.rmse_fields))});
  return md.str() + ranks.str();
}

}  // namespace

std::string write_paired_comparison(const std::string& regret_csv, const std::vector<RegretRow>& regret,
                                    const PlanSetting& setting, const std::string& data_dir,
                                    const std::string& tables_dir, FieldMode fields) {
  const std::string rmse_csv = (std::filesystem::path(regret_csv).parent_path() / "kernel_rmse.csv").string();
  const bool have_rmse = std::filesystem::exists(rmse_csv);
  const PairedComparison pc = compare_paired(have_rmse ? read_kernel_rmse(rmse_csv) : std::vector<RmseRecord>{},
                                             regret, setting, fields);
  write_paired_csvs(pc, data_dir, tables_dir);
  const std::string heading = "\n## Paired over fields: " + (pc.candidate.empty() ? std::string("–") : pc.candidate) +
                              " against each baseline\n\n";
  if (pc.baselines.empty()) return heading + no_baseline_markdown(pc);
  return heading + paired_tests_markdown(pc, setting, fields, have_rmse) + kernel_ranks_markdown(pc);
}

}  // namespace safepath::study
