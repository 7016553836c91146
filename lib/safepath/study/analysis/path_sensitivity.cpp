#include "safepath/study/analysis/path_sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "safepath/core/math.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/study/analysis/path_claims.hpp"
#include "safepath/study/analysis/path_rows.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/schema/paths.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

namespace safepath::study {

namespace {

using SettingKey = std::tuple<double, double, double>;  // hull length, acceptance distance, dilation

double relative_gap_pct(double executed, double planned) {
  return planned > 0 ? 100.0 * (executed - planned) / planned : kNaN;
}

// Per planner: the gaps of one setting. Each seed's value is the mean over
// the scenarios where both its planned and executed paths exist.
SensitivitySetting::Gap gap_of(const std::string& planner, const std::vector<PathRow>& rows) {
  SensitivitySetting::Gap g;
  g.planner = planner;
  std::map<std::tuple<std::string, std::uint64_t>, const PathRow*> planned;
  for (const auto& r : rows)
    if (r.planner == planner && r.phase == "planned" && r.solved()) planned[{r.scenario, r.seed}] = &r;
  struct Sums {
    double length = 0, cost = 0, gp = 0, truth = 0;
    int n = 0;
  };
  std::map<std::uint64_t, Sums> per_seed;
  for (const auto& r : rows) {
    if (r.planner != planner || r.phase != "executed" || r.status == "not_run") continue;
    ++g.runs;
    g.reached += r.status == "reached" || r.status == "captured";  // arrived (vessel::arrived)
    auto it = planned.find({r.scenario, r.seed});
    if (it == planned.end() || !r.solved()) continue;
    const PathRow& p = *it->second;
    Sums& s = per_seed[r.seed];
    s.length += relative_gap_pct(r.length_m, p.length_m);
    s.cost += relative_gap_pct(r.cost, p.cost);
    s.gp += relative_gap_pct(r.complexity_gp, p.complexity_gp);
    s.truth += relative_gap_pct(r.complexity_truth, p.complexity_truth);
    ++s.n;
  }
  std::vector<double> length, cost, gp, truth;
  for (const auto& [seed, s] : per_seed) {
    length.push_back(s.length / s.n), cost.push_back(s.cost / s.n);
    gp.push_back(s.gp / s.n), truth.push_back(s.truth / s.n);
  }
  g.length = mean_sd(length), g.cost = mean_sd(cost), g.complexity_gp = mean_sd(gp), g.complexity_truth = mean_sd(truth);
  return g;
}

std::string label_of(double length, double r, double dilation, double main_dilation) {
  std::string s = io::format_number(length) + " m hull, R = " + io::format_number(r) + " m";
  if (dilation != main_dilation) s += ", dilation " + io::format_number(dilation) + " m";
  return s;
}

}  // namespace

std::vector<SensitivitySetting> read_sensitivity(const std::string& csv) {
  namespace col = schema::paths_sensitivity;
  const io::SchemaTable t = io::read_schema_csv(csv, col::schema());
  const std::vector<PathRow> rows = read_path_rows(csv);
  std::vector<SettingKey> order;
  std::map<SettingKey, std::vector<PathRow>> by_setting;
  std::map<SettingKey, double> radius;
  for (std::size_t i = 0; i < t.size(); ++i) {
    SettingKey key;
    try {
      key = {std::stod(t.text(i, col::vessel_length_m)), std::stod(t.text(i, col::switch_distance_m)),
             std::stod(t.text(i, col::dilation_m))};
      radius[key] = std::stod(t.text(i, col::turning_radius_m));
    } catch (const std::exception&) {
      throw core::InputError(csv, "line " + std::to_string(t.line(i)),
                           "numbers in vessel_length_m, switch_distance_m, dilation_m and turning_radius_m");
    }
    if (!by_setting.count(key)) order.push_back(key);
    by_setting[key].push_back(rows[i]);
  }
  // The dilation most settings share is the study's own; the others are its variations.
  std::map<double, int> dilation_count;
  for (const auto& k : order) ++dilation_count[std::get<2>(k)];
  const double main_dilation =
      order.empty() ? 0
                    : std::max_element(dilation_count.begin(), dilation_count.end(),
                                       [](auto& a, auto& b) { return a.second < b.second; })->first;
  std::vector<SensitivitySetting> out;
  for (const auto& key : order) {
    const auto& [length, r, dilation] = key;
    SensitivitySetting s;
    s.vessel_length_m = length, s.switch_distance_m = r, s.dilation_m = dilation, s.turning_radius_m = radius[key];
    s.label = label_of(length, r, dilation, main_dilation);
    const auto& rs = by_setting[key];
    s.alpha = rs.front().alpha;
    std::vector<std::string> planners;
    for (const auto& row : rs)
      if (std::find(planners.begin(), planners.end(), row.planner) == planners.end()) planners.push_back(row.planner);
    for (const auto& p : planners) s.gaps.push_back(gap_of(p, rs));
    s.claims = check_executed_claims(rs);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace safepath::study
