#include "study/kernel_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"

namespace safepath::study {

namespace {

std::string fixed(double v, int decimals = 4) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

template <class T>
bool contains(const std::vector<T>& v, const T& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::string join(const std::vector<std::string>& v, const std::string& sep = ", ") {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s.empty() ? "none" : s;
}

// Per scenario: the kernel with the lowest (or highest) mean RMSE.
struct ByScenario {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const KernelScore*>> scores;
};

ByScenario group(const std::vector<KernelScore>& scores) {
  ByScenario g;
  for (const auto& s : scores) {
    if (!g.scores.count(s.scenario)) g.order.push_back(s.scenario);
    g.scores[s.scenario].push_back(&s);
  }
  return g;
}

const KernelScore* find(const std::vector<const KernelScore*>& v, const std::string& kernel) {
  for (const auto* s : v)
    if (s->kernel == kernel) return s;
  return nullptr;
}

}  // namespace

std::vector<RmseRecord> read_kernel_rmse(const std::string& csv_path) {
  const io::TextTable t = io::read_text_csv(csv_path);
  const auto cs = t.column_index("scenario"), ck = t.column_index("kernel"), cseed = t.column_index("seed"),
             ct = t.column_index("turn"), cr = t.column_index("rmse");
  std::vector<RmseRecord> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    RmseRecord rec;
    rec.scenario = r[cs];
    rec.kernel = r[ck];
    try {
      rec.seed = std::stoull(r[cseed]);
      rec.turn = std::stoi(r[ct]);
      rec.rmse = std::stod(r[cr]);
    } catch (const std::exception&) {
      throw io::InputError(csv_path, "line " + std::to_string(i + 2), "numbers in seed, turn and rmse");
    }
    out.push_back(rec);
  }
  return out;
}

void write_kernel_summary(const std::string& rmse_csv, const std::string& summary_csv) {
  const auto records = read_kernel_rmse(rmse_csv);
  struct Acc {
    double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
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

std::vector<KernelScore> score_kernels(const std::vector<RmseRecord>& records) {
  // Mean over seeds per (scenario, kernel, turn) first, then over turns.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::map<int, std::pair<double, int>>> curves;
  for (const auto& r : records) {
    const auto key = std::make_pair(r.scenario, r.kernel);
    if (!curves.count(key)) order.push_back(key);
    auto& point = curves[key][r.turn];
    point.first += r.rmse;
    ++point.second;
  }
  std::vector<KernelScore> scores;
  for (const auto& key : order) {
    const auto& curve = curves[key];
    KernelScore s{key.first, key.second};
    double sum = 0;
    for (const auto& [turn, p] : curve) sum += p.first / p.second;
    s.mean_rmse = sum / curve.size();
    s.final_rmse = curve.rbegin()->second.first / curve.rbegin()->second.second;
    const double first = curve.begin()->second.first / curve.begin()->second.second;
    auto early = curve.upper_bound(12);
    if (early != curve.begin()) --early;
    const double at12 = early->second.first / early->second.second;
    s.early_drop = first > 0 ? (first - at12) / first : 0.0;
    scores.push_back(s);
  }
  return scores;
}

std::vector<ClaimCheck> check_kernel_claims(const std::vector<KernelScore>& scores) {
  const ByScenario g = group(scores);
  std::vector<ClaimCheck> claims;
  auto has_all = [&](const std::vector<std::string>& kernels) {
    for (const auto& sc : g.order)
      for (const auto& k : kernels)
        if (!find(g.scores.at(sc), k)) return false;
    return !g.order.empty();
  };
  auto best = [&](const std::string& sc) {
    const auto& v = g.scores.at(sc);
    return *std::min_element(v.begin(), v.end(), [](auto* a, auto* b) { return a->mean_rmse < b->mean_rmse; });
  };
  auto worst = [&](const std::string& sc) {
    const auto& v = g.scores.at(sc);
    return *std::max_element(v.begin(), v.end(), [](auto* a, auto* b) { return a->mean_rmse < b->mean_rmse; });
  };
  const std::vector<std::string> all5{"se", "matern3", "matern5", "nn", "matern_add"};
  const std::vector<std::string> not_d{"a", "b", "c", "e", "f"};
  const std::string untested = "not tested: needs the five paper kernels";

  {  // K1
    ClaimCheck c{"K1", "additive Matérn has the lowest RMSE in every scenario but d (5 of 6)", "", untested};
    if (has_all(all5)) {
      std::vector<std::string> wins, others;
      for (const auto& sc : g.order)
        (best(sc)->kernel == "matern_add" ? wins : others).push_back(sc + (best(sc)->kernel == "matern_add" ? "" : " (" + best(sc)->kernel + ")"));
      bool holds = true;
      for (const auto& sc : not_d)
        if (g.scores.count(sc) && best(sc)->kernel != "matern_add") holds = false;
      c.found = "lowest in " + join(wins) + " (" + count_of(wins.size(), g.order.size()) + "); best elsewhere: " + join(others);
      c.verdict = holds ? "holds" : "does not hold";
    }
    claims.push_back(c);
  }
  {  // K2
    ClaimCheck c{"K2", "the Matérn kernels beat SE in 5 of 6 scenarios (a, b, c, e, f)", "", untested};
    if (has_all(all5)) {
      std::vector<std::string> beat;
      bool holds = true;
      for (const auto& sc : g.order) {
        const auto& v = g.scores.at(sc);
        const double se = find(v, "se")->mean_rmse;
        const bool wins = find(v, "matern3")->mean_rmse < se && find(v, "matern5")->mean_rmse < se;
        if (wins) beat.push_back(sc);
        if (contains(not_d, sc) && !wins) holds = false;
      }
      c.found = "Matérn 3/2 and 5/2 both below SE in " + join(beat) + " (" + count_of(beat.size(), g.order.size()) + ")";
      c.verdict = holds ? "holds" : "does not hold";
    }
    claims.push_back(c);
  }
  {  // K3
    ClaimCheck c{"K3", "NN is worst in every scenario but b and d (4 of 6)", "", untested};
    if (has_all(all5)) {
      std::vector<std::string> worst_in;
      bool holds = true;
      for (const auto& sc : g.order) {
        const bool w = worst(sc)->kernel == "nn";
        if (w) worst_in.push_back(sc);
        if ((sc == "a" || sc == "c" || sc == "e" || sc == "f") && !w) holds = false;
      }
      c.found = "NN worst in " + join(worst_in) + " (" + count_of(worst_in.size(), g.order.size()) + ")";
      c.verdict = holds ? "holds" : "does not hold";
    }
    claims.push_back(c);
  }
  {  // K4
    ClaimCheck c{"K4", "on feature-rich scenarios additive Matérn's RMSE falls fastest in early turns", "", untested};
    if (has_all(all5)) {
      std::vector<std::string> fastest, other;
      for (const auto& sc : g.order) {
        if (!contains(not_d, sc)) continue;
        const auto& v = g.scores.at(sc);
        const auto* top = *std::max_element(v.begin(), v.end(), [](auto* a, auto* b) { return a->early_drop < b->early_drop; });
        (top->kernel == "matern_add" ? fastest : other).push_back(sc + (top->kernel == "matern_add" ? "" : " (" + top->kernel + ")"));
      }
      c.found = "largest relative RMSE fall over turns 1-12 in " + join(fastest) + "; fastest elsewhere: " + join(other);
      c.verdict = other.empty() && !fastest.empty() ? "holds" : "does not hold";
    }
    claims.push_back(c);
  }
  return claims;
}

void write_kernel_tables(const std::string& rmse_csv, const std::string& tables_dir) {
  const auto scores = score_kernels(read_kernel_rmse(rmse_csv));
  const ByScenario g = group(scores);
  std::vector<std::string> kernels;
  for (const auto& s : scores)
    if (!contains(kernels, s.kernel)) kernels.push_back(s.kernel);

  io::CsvWriter csv(tables_dir + "/kernel_ranking.csv",
                    {"scenario", "kernel", "final_rmse", "mean_rmse", "rank_mean", "early_drop"});
  std::ostringstream md;
  md << "Mean RMSE over all recorded turns / final RMSE, per scenario (lower is better; **bold**: best mean "
        "in the scenario; mean over seeds).\n\n| scenario |";
  for (const auto& k : kernels) md << " " << k << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < kernels.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& sc : g.order) {
    auto v = g.scores.at(sc);
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->mean_rmse < b->mean_rmse; });
    md << "| " << sc << " |";
    for (const auto& k : kernels) {
      const KernelScore* s = find(v, k);
      if (!s) {
        md << " – |";
        continue;
      }
      const bool top = s == v.front();
      md << " " << (top ? "**" : "") << fixed(s->mean_rmse) << (top ? "**" : "") << " / " << fixed(s->final_rmse) << " |";
    }
    md << "\n";
    for (std::size_t rank = 0; rank < v.size(); ++rank)
      csv.row(sc, v[rank]->kernel, v[rank]->final_rmse, v[rank]->mean_rmse, static_cast<int>(rank + 1), v[rank]->early_drop);
  }
  csv.commit();
  io::write_file_atomically(tables_dir + "/kernel_ranking.md", md.str());

  write_claims(tables_dir, "kernel_claims", check_kernel_claims(scores));
}

}  // namespace safepath::study
