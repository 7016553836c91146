#include "study/path_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"
#include "study/path_study.hpp"

namespace safepath::study {

namespace {

std::string fixed(double v, int decimals = 1) {
  if (!std::isfinite(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s.empty() ? "none" : s;
}

// Index of means by key.
struct Index {
  std::map<std::tuple<std::string, std::string, double, std::string>, const PathRecord*> by_key;
  std::vector<std::string> scenarios, planners;
  std::vector<double> alphas;
  const PathRecord* get(const std::string& s, const std::string& p, double a, const std::string& phase) const {
    auto it = by_key.find({s, p, a, phase});
    return it == by_key.end() || it->second->n == 0 ? nullptr : it->second;
  }
};

Index index(const std::vector<PathRecord>& means) {
  Index ix;
  for (const auto& r : means) {
    ix.by_key[{r.scenario, r.planner, r.alpha, r.phase}] = &r;
    if (std::find(ix.scenarios.begin(), ix.scenarios.end(), r.scenario) == ix.scenarios.end()) ix.scenarios.push_back(r.scenario);
    if (std::find(ix.planners.begin(), ix.planners.end(), r.planner) == ix.planners.end()) ix.planners.push_back(r.planner);
    if (std::find(ix.alphas.begin(), ix.alphas.end(), r.alpha) == ix.alphas.end()) ix.alphas.push_back(r.alpha);
  }
  std::sort(ix.alphas.begin(), ix.alphas.end());
  return ix;
}

const char* planner_title(const std::string& p) { return p == "astar" ? "A*" : p == "rrtstar" ? "RRT*" : p.c_str(); }

}  // namespace

std::vector<PathRecord> read_path_means(const std::string& paths_csv) {
  const io::TextTable t = io::read_text_csv(paths_csv);
  const auto c = [&](const char* name) { return t.column_index(name); };
  const auto cs = c("scenario"), cp = c("planner"), ca = c("alpha"), cph = c("phase"), cl = c("length_m"),
             cg = c("complexity_gp"), ct = c("complexity_truth"), cc = c("cost"), cm = c("mean_c"), cx = c("max_c"),
             cst = c("status");
  std::vector<PathRecord> out;
  std::map<std::tuple<std::string, std::string, double, std::string>, std::size_t> at;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    double alpha, v[6];
    try {
      alpha = std::stod(r[ca]);
      const std::size_t cols[6] = {cl, cg, ct, cc, cm, cx};
      for (int k = 0; k < 6; ++k) v[k] = std::stod(r[cols[k]]);
    } catch (const std::exception&) {
      throw io::InputError(paths_csv, "line " + std::to_string(i + 2), "numbers (or nan) in the metric columns");
    }
    const auto key = std::make_tuple(r[cs], r[cp], alpha, r[cph]);
    if (!at.count(key)) {
      at[key] = out.size();
      PathRecord rec;
      rec.scenario = r[cs], rec.planner = r[cp], rec.alpha = alpha, rec.phase = r[cph], rec.status = r[cst];
      out.push_back(rec);
    }
    PathRecord& rec = out[at[key]];
    if (std::isnan(v[0])) continue;  // unsolved: not in the means
    rec.length_m += v[0], rec.complexity_gp += v[1], rec.complexity_truth += v[2], rec.cost += v[3];
    rec.mean_c += v[4], rec.max_c = std::max(rec.max_c, v[5]);
    ++rec.n;
    if (rec.n > 1 && rec.status != r[cst]) rec.status = "mixed";
  }
  for (auto& rec : out) {
    if (rec.n == 0) {
      rec.length_m = rec.complexity_gp = rec.complexity_truth = rec.cost = rec.mean_c = rec.max_c = NAN;
      continue;
    }
    rec.length_m /= rec.n, rec.complexity_gp /= rec.n, rec.complexity_truth /= rec.n, rec.cost /= rec.n, rec.mean_c /= rec.n;
  }
  return out;
}

std::vector<ClaimCheck> check_path_claims(const std::vector<PathRecord>& means) {
  const Index ix = index(means);
  std::vector<ClaimCheck> claims;
  const double a075 = 0.75;
  const bool has075 = std::find(ix.alphas.begin(), ix.alphas.end(), a075) != ix.alphas.end();
  const bool both = ix.get(ix.scenarios.empty() ? "" : ix.scenarios[0], "astar", ix.alphas.empty() ? 0 : ix.alphas[0], "planned") &&
                    ix.get(ix.scenarios.empty() ? "" : ix.scenarios[0], "rrtstar", ix.alphas.empty() ? 0 : ix.alphas[0], "planned");

  {  // P1: monotone trade-off, per scenario and planner (1 % slack for sampling noise).
    ClaimCheck c{"P1", "as α grows, accumulated complexity falls and length rises", "", "not tested: needs several α"};
    if (ix.alphas.size() >= 2) {
      std::size_t ok = 0, n = 0;
      std::vector<std::string> broken;
      for (const auto& s : ix.scenarios)
        for (const auto& p : ix.planners) {
          bool mono = true, any = false;
          const PathRecord* prev = nullptr;
          for (double a : ix.alphas) {
            const PathRecord* r = ix.get(s, p, a, "planned");
            if (!r) continue;
            any = true;
            if (prev && (r->complexity_gp > prev->complexity_gp * 1.01 || r->length_m < prev->length_m * 0.99)) mono = false;
            prev = r;
          }
          if (!any) continue;
          ++n;
          if (mono) ++ok;
          else broken.push_back(s + " " + planner_title(p));
        }
      c.found = "monotone (within 1 %) for " + count_of(ok, n) + " scenario-planner pairs; not for: " + join(broken);
      c.verdict = ok == n ? "holds" : ok * 2 > n ? "holds in most cases" : "does not hold";
    }
    claims.push_back(c);
  }
  {  // P2: the knee of the mean (length, chi) curve: farthest point from the chord, normalised axes.
    ClaimCheck c{"P2", "α = 0.75 lies near the knee of that trade-off", "", "not tested: needs α = 0.75 and at least 3 α"};
    if (has075 && ix.alphas.size() >= 3) {
      std::vector<std::string> knees;
      bool holds = true;
      for (const auto& p : ix.planners) {
        std::vector<double> L, X;
        for (double a : ix.alphas) {
          double l = 0, x = 0;
          int k = 0;
          for (const auto& s : ix.scenarios)
            if (const PathRecord* r = ix.get(s, p, a, "planned")) l += r->length_m, x += r->complexity_gp, ++k;
          L.push_back(k ? l / k : NAN), X.push_back(k ? x / k : NAN);
        }
        const double l0 = L.front(), l1 = L.back(), x0 = X.front(), x1 = X.back();
        std::size_t knee = 0;
        double best = -1;
        for (std::size_t i = 0; i < L.size(); ++i) {
          const double u = (l1 != l0) ? (L[i] - l0) / (l1 - l0) : 0, w = (x1 != x0) ? (X[i] - x0) / (x1 - x0) : 0;
          const double d = std::abs(u - w) / std::sqrt(2.0);  // distance to the chord from (0,0) to (1,1)
          if (d > best) best = d, knee = i;
        }
        knees.push_back(std::string(planner_title(p)) + ": α = " + alpha_label(ix.alphas[knee]));
        const auto i075 = static_cast<std::size_t>(std::find(ix.alphas.begin(), ix.alphas.end(), a075) - ix.alphas.begin());
        if (knee != i075) holds = false;
      }
      c.found = "knee (farthest from the chord of mean length vs mean χ) at " + join(knees);
      c.verdict = holds ? "holds" : "does not hold";
    }
    claims.push_back(c);
  }
  auto per_scenario = [&](const std::string& id, const std::string& paper, auto&& test, const std::vector<std::string>& only,
                          const std::string& what) {
    ClaimCheck c{id, paper, "", "not tested: needs A*, RRT* and α = 0.75"};
    if (has075 && both) {
      std::vector<std::string> yes, no;
      for (const auto& s : ix.scenarios) {
        if (!only.empty() && std::find(only.begin(), only.end(), s) == only.end()) continue;
        const int r = test(s);
        if (r < 0) continue;
        (r ? yes : no).push_back(s);
      }
      c.found = what + " in " + join(yes) + " (" + count_of(yes.size(), yes.size() + no.size()) + ")";
      c.verdict = yes.empty() && no.empty() ? "not tested: scenarios missing" : no.empty() ? "holds" : "does not hold";
    }
    return c;
  };
  claims.push_back(per_scenario("P3", "RRT* paths are longer than A* paths in scenarios c–f",
                                [&](const std::string& s) {
                                  auto* a = ix.get(s, "astar", a075, "planned");
                                  auto* r = ix.get(s, "rrtstar", a075, "planned");
                                  return a && r ? int(r->length_m > a->length_m) : -1;
                                },
                                {"c", "d", "e", "f"}, "RRT* longer than A* (planned, α = 0.75)"));
  claims.push_back(per_scenario("P4", "in scenario c, A* has clearly lower cost than RRT* (α = 0.75)",
                                [&](const std::string& s) {
                                  auto* a = ix.get(s, "astar", a075, "planned");
                                  auto* r = ix.get(s, "rrtstar", a075, "planned");
                                  return a && r ? int(a->cost < 0.95 * r->cost) : -1;
                                },
                                {"c"}, "A* cost at least 5 % below RRT*"));
  {  // P5-P7 compare executed with planned at alpha = 0.75.
    ClaimCheck p5{"P5", "executed paths are longer and costlier than planned ones in most scenarios", "",
                  "not tested: needs α = 0.75"};
    ClaimCheck p6{"P6", "the planned-vs-executed difference is smaller for RRT* than for A*", "", p5.verdict};
    ClaimCheck p7{"P7", "executed accumulated complexity exceeds planned, most for A*", "", p5.verdict};
    if (has075) {
      std::size_t longer_costlier = 0, pairs = 0, chi_up = 0;
      std::map<std::string, std::pair<double, int>> cost_gap, chi_gap;
      for (const auto& s : ix.scenarios)
        for (const auto& p : ix.planners) {
          auto* pl = ix.get(s, p, a075, "planned");
          auto* ex = ix.get(s, p, a075, "executed");
          if (!pl || !ex) continue;
          ++pairs;
          longer_costlier += ex->length_m > pl->length_m && ex->cost > pl->cost;
          chi_up += ex->complexity_gp > pl->complexity_gp;
          auto& g = cost_gap[p];
          g.first += std::abs(ex->cost - pl->cost) / pl->cost, ++g.second;
          auto& h = chi_gap[p];
          h.first += (ex->complexity_gp - pl->complexity_gp) / std::max(pl->complexity_gp, 1e-9), ++h.second;
        }
      auto mean = [](const std::pair<double, int>& g) { return g.second ? g.first / g.second : NAN; };
      p5.found = "executed both longer and costlier for " + count_of(longer_costlier, pairs) + " scenario-planner pairs";
      p5.verdict = pairs == 0 ? "not tested" : longer_costlier * 2 > pairs ? "holds" : "does not hold";
      if (cost_gap.count("astar") && cost_gap.count("rrtstar")) {
        const double ga = mean(cost_gap["astar"]), gr = mean(cost_gap["rrtstar"]);
        p6.found = "mean absolute executed-vs-planned cost difference: A* " + fixed(100 * ga, 2) + " %, RRT* " + fixed(100 * gr, 2) + " %";
        p6.verdict = gr < ga ? "holds" : "does not hold";
        const double ca = mean(chi_gap["astar"]), cr = mean(chi_gap["rrtstar"]);
        p7.found = "executed χ above planned for " + count_of(chi_up, pairs) + " pairs; mean change A* " +
                   fixed(100 * ca, 2) + " %, RRT* " + fixed(100 * cr, 2) + " %";
        p7.verdict = chi_up * 2 > pairs && ca > cr ? "holds" : "does not hold";
      } else {
        p6.verdict = p7.verdict = "not tested: needs both planners";
      }
    }
    claims.push_back(p5);
    claims.push_back(p6);
    claims.push_back(p7);
  }
  return claims;
}

void write_path_tables(const std::string& paths_csv, const std::string& data_dir, const std::string& tables_dir) {
  const std::vector<PathRecord> means = read_path_means(paths_csv);
  const Index ix = index(means);

  io::CsvWriter summary(tables_dir + "/paths_summary.csv",
                        {"scenario", "planner", "alpha", "phase", "n_seeds", "length_m", "complexity_gp",
                         "complexity_truth", "cost", "mean_c", "max_c", "status"});
  for (const auto& r : means)
    summary.row(r.scenario, r.planner, alpha_label(r.alpha), r.phase, r.n, r.length_m, r.complexity_gp,
                r.complexity_truth, r.cost, r.mean_c, r.max_c, r.status);
  summary.commit();

  // The α trade-off (planned paths on the GP field, mean over scenarios).
  io::CsvWriter alpha(data_dir + "/alpha_summary.csv",
                      {"planner", "alpha", "alpha_index", "length_m", "mean_c", "max_c", "complexity_gp"});
  for (const auto& p : ix.planners)
    for (std::size_t i = 0; i < ix.alphas.size(); ++i) {
      double l = 0, m = 0, x = 0, g = 0;
      int k = 0;
      for (const auto& s : ix.scenarios)
        if (const PathRecord* r = ix.get(s, p, ix.alphas[i], "planned"))
          l += r->length_m, m += r->mean_c, x += r->max_c, g += r->complexity_gp, ++k;
      if (k) alpha.row(p, alpha_label(ix.alphas[i]), static_cast<int>(i), l / k, m / k, x / k, g / k);
    }
  alpha.commit();

  // Wide tables for the clustered bar charts: one file per alpha.
  const std::vector<std::string> metrics{"cost", "complexity_gp", "length_m"};
  const std::vector<std::pair<std::string, std::string>> series{
      {"astar", "planned"}, {"rrtstar", "planned"}, {"astar", "executed"}, {"rrtstar", "executed"}};
  std::ostringstream md;
  md << "Means over seeds; χ is the accumulated complexity ∫c ds on the GP field (as the paper) and on the ground "
        "truth; cost = length + α·χ_GP.\n";
  for (double a : ix.alphas) {
    std::vector<std::string> header{"scenario"};
    for (const auto& m : metrics)
      for (const auto& [p, ph] : series) header.push_back(m + "_" + p + "_" + ph);
    io::CsvWriter wide(data_dir + "/paths_wide_a" + alpha_label(a) + ".csv", header);
    md << "\n### α = " << alpha_label(a) << "\n\n| scenario | planner | phase | cost | length (m) | χ GP | χ truth | mean c | max c | status |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& s : ix.scenarios) {
      std::vector<std::string> cells{s};
      for (const auto& m : metrics)
        for (const auto& [p, ph] : series) {
          const PathRecord* r = ix.get(s, p, a, ph);
          const double v = !r ? NAN : m == "cost" ? r->cost : m == "complexity_gp" ? r->complexity_gp : r->length_m;
          cells.push_back(io::format_number(v));
        }
      wide.write_row(cells);
      for (const auto& [p, ph] : series) {
        auto it = ix.by_key.find({s, p, a, ph});
        if (it == ix.by_key.end()) continue;
        const PathRecord& r = *it->second;
        md << "| " << s << " | " << planner_title(p) << " | " << ph << " | " << fixed(r.cost) << " | " << fixed(r.length_m)
           << " | " << fixed(r.complexity_gp) << " | " << fixed(r.complexity_truth) << " | " << fixed(r.mean_c, 3)
           << " | " << fixed(r.max_c, 3) << " | " << r.status << " |\n";
      }
    }
    wide.commit();
  }
  io::write_file_atomically(tables_dir + "/paths.md", md.str());

  write_claims(tables_dir, "path_claims", check_path_claims(means));
}

}  // namespace safepath::study
