#include "safepath/study/analysis/path_queries.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include "safepath/io/csv.hpp"
#include "safepath/plan/risk.hpp"
#include "safepath/problem/truth_score.hpp"
#include "safepath/study/analysis/stats.hpp"
#include "safepath/study/schema/kernel_regret.hpp"
#include "safepath/study/schema/paths.hpp"

namespace safepath::study {

std::vector<QueryPathRow> read_query_path_rows(const std::string& csv) {
  namespace col = schema::paths_queries;
  const io::SchemaTable t = io::read_schema_csv(csv, col::schema());
  std::vector<QueryPathRow> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    QueryPathRow r;
    r.scenario = t.text(i, col::scenario), r.field = t.text(i, col::field), r.planner = t.text(i, col::planner);
    r.phase = t.text(i, col::phase), r.status = t.text(i, col::status), r.safety = t.text(i, col::safety);
    r.seed = static_cast<std::uint64_t>(t.number(i, col::seed));
    r.query = static_cast<int>(t.number(i, col::query));
    r.hard = t.number(i, col::hard) != 0;
    r.relative_regret = t.number(i, col::relative_regret);
    out.push_back(r);
  }
  return out;
}

std::vector<QueryPathRow> read_regret_query_rows(const std::string& csv) {
  std::vector<QueryPathRow> out = read_query_path_rows(csv);  // its columns are a superset of paths_queries.csv's
  namespace col = schema::kernel_regret_queries;
  const io::SchemaTable t = io::read_schema_csv(csv, col::schema());
  for (std::size_t i = 0; i < t.size(); ++i) {
    out[i].kernel = t.text(i, col::kernel);
    out[i].turn = static_cast<int>(t.number(i, col::turn));
    out[i].kappa = t.number(i, col::kappa);
  }
  return out;
}

std::vector<QueryPathRow> regret_rows_at_full_survey(const std::vector<QueryPathRow>& rows) {
  std::map<std::tuple<std::string, std::string, std::uint64_t>, int> last;  // (scenario, kernel, seed) -> turn
  for (const QueryPathRow& r : rows) {
    int& t = last[{r.scenario, r.kernel, r.seed}];
    t = std::max(t, r.turn);
  }
  const std::string first_kernel = rows.empty() ? "" : rows.front().kernel;
  std::vector<QueryPathRow> out;
  for (const QueryPathRow& r : rows)
    if (r.turn == 0 && r.kernel == first_kernel) out.push_back(r);
  for (const QueryPathRow& r : rows)
    if (r.turn != 0 && r.turn == last[{r.scenario, r.kernel, r.seed}]) {
      out.push_back(r);
      out.back().planner = regret_plan_label(r);
    }
  return out;
}

std::string regret_plan_label(const QueryPathRow& r) {
  return r.kappa == 0 ? r.kernel : r.kernel + " μ+" + plan::kappa_label(r.kappa) + "σ";
}

std::vector<QueryOutcomes> query_outcomes(const std::vector<QueryPathRow>& rows, bool hard_only) {
  std::vector<QueryOutcomes> out;
  std::map<std::pair<std::string, std::string>, std::size_t> at;
  std::vector<std::vector<double>> regrets;
  for (const QueryPathRow& r : rows) {
    if (hard_only && !r.hard) continue;
    const auto key = std::make_pair(r.planner, r.phase);
    auto it = at.find(key);
    if (it == at.end()) {
      it = at.emplace(key, out.size()).first;
      out.push_back({r.planner, r.phase});
      regrets.emplace_back();
    }
    QueryOutcomes& o = out[it->second];
    ++o.n;
    o.safe += r.safety == "safe", o.margin += r.safety == "margin", o.unsafe += r.safety == "unsafe";
    o.unsolved += r.safety == "unsolved";
    o.good += problem::is_good(r.safety, r.relative_regret);
    o.arrived += r.status == "reached" || r.status == "captured";
    if (r.safety == "safe") regrets[it->second].push_back(r.relative_regret);
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i].median_safe_regret = median_of(regrets[i]);
  return out;
}

std::vector<QueryHardness> query_hardness(const std::vector<QueryPathRow>& rows) {
  std::vector<QueryHardness> out;
  std::set<std::pair<std::string, int>> seen;  // (field, query)
  for (const QueryPathRow& r : rows) {
    if (!seen.insert({r.field, r.query}).second) continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const QueryHardness& h) { return h.scenario == r.scenario; });
    if (it == out.end()) it = out.insert(out.end(), {r.scenario});
    ++it->queries;
    it->hard += r.hard;
  }
  return out;
}

}  // namespace safepath::study
