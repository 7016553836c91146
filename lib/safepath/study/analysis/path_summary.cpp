#include "safepath/study/analysis/path_summary.hpp"

#include <array>
#include <map>

#include "safepath/study/analysis/path_index.hpp"

namespace safepath::study {

using path_index::Key;
using path_index::spread;

std::vector<PathRecord> path_means(const std::vector<PathRow>& rows) {
  std::vector<PathRecord> out;
  std::map<Key, std::size_t> at;
  // Per record, the solved seeds' values of the metrics the tables show with a spread.
  std::vector<std::array<std::vector<double>, 4>> values;
  for (const auto& r : rows) {
    const Key key{r.scenario, r.planner, r.alpha, r.phase};
    if (!at.count(key)) {
      at[key] = out.size();
      PathRecord rec;
      rec.scenario = r.scenario, rec.planner = r.planner, rec.alpha = r.alpha, rec.phase = r.phase, rec.status = r.status;
      out.push_back(rec);
      values.emplace_back();
    }
    PathRecord& rec = out[at[key]];
    if (!r.solved()) continue;  // unsolved: not in the means
    rec.length_m += r.length_m, rec.complexity_gp += r.complexity_gp, rec.complexity_truth += r.complexity_truth;
    rec.cost += r.cost, rec.mean_c += r.mean_c, rec.max_c += r.max_c;
    auto& v = values[at[key]];
    v[0].push_back(r.length_m), v[1].push_back(r.complexity_gp), v[2].push_back(r.complexity_truth), v[3].push_back(r.cost);
    ++rec.n;
    if (rec.n > 1 && rec.status != r.status) rec.status = "mixed";
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    PathRecord& rec = out[i];
    if (rec.n == 0) {
      rec.length_m = rec.complexity_gp = rec.complexity_truth = rec.cost = rec.mean_c = rec.max_c = kNaN;
      continue;
    }
    rec.length_m /= rec.n, rec.complexity_gp /= rec.n, rec.complexity_truth /= rec.n, rec.cost /= rec.n;
    rec.mean_c /= rec.n, rec.max_c /= rec.n;
    rec.length_spread = spread(values[i][0]), rec.complexity_gp_spread = spread(values[i][1]);
    rec.complexity_truth_spread = spread(values[i][2]), rec.cost_spread = spread(values[i][3]);
  }
  return out;
}

std::vector<PathRecord> read_path_means(const std::string& paths_csv) { return path_means(read_path_rows(paths_csv)); }

}  // namespace safepath::study
