#include "safepath/problem/queries.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/hash.hpp"
#include "safepath/core/seeds.hpp"
#include "safepath/field/angles.hpp"
#include "safepath/core/text.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/core/random.hpp"

namespace safepath::problem {

namespace {

// <field>.queries.csv: one row per query. The poses are what a reader takes;
// the difficulty columns record the rating, which make_scenarios --check holds
// to a fresh one.
const io::CsvSchema& queries_schema() {
  static const io::CsvSchema s("queries.csv",
                               {"query", "start_x", "start_y", "start_heading_deg", "goal_x", "goal_y",
                                "goal_heading_deg", "straight_safety", "straight_relative_regret", "oracle_detour",
                                "hard"});
  return s;
}
enum Column : std::size_t { query, start_x, start_y, start_heading_deg, goal_x, goal_y, goal_heading_deg };

// Degrees to six decimals, as scenario .json files store headings, so a pose
// reads back as it was written.
double heading_deg(double rad) { return std::round(degrees(rad) * 1e6) / 1e6; }

std::string pose_text(const field::Pose& p) {
  return "(" + core::format_number(p.x) + ", " + core::format_number(p.y) + ")";
}

}  // namespace

void check_rules(const QueryRules& r, const std::string& flag) {
  if (r.count < 1) throw core::InputError(flag, "count " + std::to_string(r.count), "at least 1 (query 0)");
  if (!(r.edge_inset_m >= 0) || !std::isfinite(r.edge_inset_m))
    throw core::InputError(flag, "edge inset " + core::format_number(r.edge_inset_m), "a non-negative distance in m");
  if (!(r.min_separation_share >= 0 && r.min_separation_share <= 1))
    throw core::InputError(flag, "separation share " + core::format_number(r.min_separation_share), "a share in [0, 1]");
  if (!(r.hard_share >= 0 && r.hard_share <= 1))
    throw core::InputError(flag, "hard share " + core::format_number(r.hard_share), "a share in [0, 1]");
  if (r.draws_per_query < 1)
    throw core::InputError(flag, "draws per query " + std::to_string(r.draws_per_query), "at least 1");
  plan::check_alpha(r.alpha, flag);
}

std::uint64_t query_seed(const scenario::Scenario& s) {
  if (scenario::is_family(s.id)) {
    const std::uint64_t family = scenario::builtin_scenario(s.id[0]).seed;
    return core::splitmix64(core::splitmix64(family ^ (s.realisation * seeds::kGolden)) ^ 0x9E7D1E5ull);
  }
  return core::splitmix64(core::fnv1a64("queries " + s.id));
}

std::string field_name(const scenario::Scenario& s) { return scenario::field_label(s.id, s.realisation); }

Difficulty rate_query(const scenario::Scenario& s, const plan::CostField& truth_cost, const Query& q, double alpha) {
  const std::string where = (s.grid_path.empty() ? s.id : s.grid_path) + " (field " + field_name(s) + ")";
  const std::string which = "query " + std::to_string(q.index);
  for (const auto& [name, pose] : {std::pair{"start", q.start}, std::pair{"goal", q.goal}}) {
    try {
      plan::check_endpoint(truth_cost, pose, name);
    } catch (const core::InputError& e) {
      throw core::InputError(where, which, std::string("its ") + name + " free on the dilated truth (" + e.what() + ")");
    }
  }
  const plan::PlanResult oracle = plan::plan_astar(truth_cost, q.start, q.goal, {alpha});
  if (oracle.status != plan::PlanStatus::Solved)
    throw core::InputError(where, which + " from " + pose_text(q.start) + " to " + pose_text(q.goal),
                           "a start and goal joined by a safe path on the truth (the dilated truth has no safe path between them)");
  Difficulty d;
  const plan::Path straight{q.start.position(), q.goal.position()};
  d.straight_cost = plan::polyline_search_cost(truth_cost, straight, alpha);
  d.oracle_cost = plan::polyline_search_cost(truth_cost, oracle.path, alpha);
  d.straight_safety = score_on_truth(straight, s.truth, truth_cost, d.straight_cost).safety;
  d.straight_relative_regret = (d.straight_cost - d.oracle_cost) / d.oracle_cost;
  d.oracle_detour = field::polyline_length(oracle.path) / field::polyline_length(straight);
  return d;
}

std::vector<RatedQuery> draw_queries(const scenario::Scenario& s, const QueryRules& rules) {
  check_rules(rules);
  const plan::CostField truth_cost = plan::cost_field(s.truth);
  std::vector<RatedQuery> kept;
  const Query first{0, s.start, s.goal};
  kept.push_back({first, rate_query(s, truth_cost, first, rules.alpha)});

  const field::Field& f = s.truth;
  const int lo_c = std::max(0, static_cast<int>(std::ceil(rules.edge_inset_m / f.cell_size() - 0.5)));
  const int hi_c = f.cols() - 1 - lo_c, hi_r = f.rows() - 1 - lo_c;
  const double min_separation = rules.min_separation_share * std::min(f.width(), f.height());
  const int easy_cap = rules.count - static_cast<int>(std::ceil(rules.hard_share * rules.count - 1e-9));
  int easy = kept.front().difficulty.hard() ? 0 : 1;
  std::vector<RatedQuery> spare;  // easy ones past the cap, in draw order, for a budget that runs out
  core::SplitMixRng rng(query_seed(s));
  const auto cell = [&](int hi) { return std::min(hi, lo_c + static_cast<int>(rng.uniform() * (hi - lo_c + 1))); };
  const long budget = static_cast<long>(rules.count) * rules.draws_per_query;
  for (long draw = 0; draw < budget && static_cast<int>(kept.size()) < rules.count && hi_c >= lo_c && hi_r >= lo_c;
       ++draw) {
    // Four draws a candidate, always, so one candidate's fate never shifts the next one's endpoints.
    const int sc = cell(hi_c), sr = cell(hi_r), gc = cell(hi_c), gr = cell(hi_r);
    const field::Point a = f.cell_center(sc, sr), b = f.cell_center(gc, gr);
    if (std::hypot(b.x - a.x, b.y - a.y) < min_separation) continue;
    if (truth_cost.is_blocked(a.x, a.y) || truth_cost.is_blocked(b.x, b.y)) continue;
    const double heading = std::atan2(b.y - a.y, b.x - a.x);
    const Query q{0, {a.x, a.y, heading}, {b.x, b.y, heading}};
    Difficulty d;
    try {
      d = rate_query(s, truth_cost, q, rules.alpha);
    } catch (const core::InputError&) {
      continue;  // not joined on the truth
    }
    if (d.hard()) {
      kept.push_back({q, d});
    } else if (easy < easy_cap) {
      kept.push_back({q, d});
      ++easy;
    } else if (static_cast<int>(spare.size()) < rules.count) {
      spare.push_back({q, d});
    }
  }
  for (std::size_t i = 0; static_cast<int>(kept.size()) < rules.count && i < spare.size(); ++i)
    kept.push_back(spare[i]);
  // Ordered so that every prefix keeps the set's hard share (at least
  // hard_share) where the draw allows, so a study that takes the first q
  // queries gets its share of the hard ones: after query 0, the next is hard
  // while fewer than ceil(share * (k + 1)) of the first k + 1 are, each kind in draw order.
  std::vector<RatedQuery> hard, easy_ones;
  for (std::size_t i = 1; i < kept.size(); ++i) (kept[i].difficulty.hard() ? hard : easy_ones).push_back(kept[i]);
  std::vector<RatedQuery> ordered{kept.front()};
  std::size_t h = 0, e = 0;
  int hard_so_far = kept.front().difficulty.hard() ? 1 : 0;
  const double target = std::max(rules.hard_share, hard_share(kept));  // the set's own share where it is higher
  while (h < hard.size() || e < easy_ones.size()) {
    const int want = static_cast<int>(std::ceil(target * static_cast<double>(ordered.size() + 1) - 1e-9));
    const bool take_hard = h < hard.size() && (hard_so_far < want || e == easy_ones.size());
    ordered.push_back(take_hard ? hard[h++] : easy_ones[e++]);
    hard_so_far += take_hard;
  }
  for (std::size_t i = 0; i < ordered.size(); ++i) ordered[i].query.index = static_cast<int>(i);
  return ordered;
}

std::string queries_path(const scenario::Scenario& s) {
  if (s.realisation != 1 || s.grid_path.empty() || s.grid_path.find('#') != std::string::npos) return "";
  std::filesystem::path p(s.grid_path);
  return (p.parent_path() / (p.stem().string() + ".queries.csv")).string();
}

std::vector<RatedQuery> field_queries(const scenario::Scenario& s, const QueryRules& rules) {
  const std::string path = queries_path(s);
  if (path.empty() || !std::filesystem::exists(path)) return draw_queries(s, rules);
  check_rules(rules);
  const plan::CostField truth_cost = plan::cost_field(s.truth);
  std::vector<RatedQuery> out;
  for (const Query& q : read_queries(path)) out.push_back({q, rate_query(s, truth_cost, q, rules.alpha)});
  return out;
}

std::string queries_csv(const std::vector<RatedQuery>& queries) {
  const io::CsvSchema& schema = queries_schema();
  std::string out = schema.header() + "\n";
  for (const RatedQuery& r : queries) {
    const Query& q = r.query;
    const Difficulty& d = r.difficulty;
    out += schema.line({std::to_string(q.index), core::format_number(q.start.x), core::format_number(q.start.y),
                        core::format_number(heading_deg(q.start.heading)), core::format_number(q.goal.x),
                        core::format_number(q.goal.y), core::format_number(heading_deg(q.goal.heading)),
                        d.straight_safety, core::format_number(d.straight_relative_regret),
                        core::format_number(d.oracle_detour), d.hard() ? "1" : "0"});
  }
  return out;
}

std::vector<Query> parse_queries(const std::string& text, const std::string& source) {
  const io::SchemaTable t = io::parse_schema_csv(text, source, queries_schema());
  std::vector<Query> out;
  for (std::size_t row = 0; row < t.size(); ++row) {
    Query q;
    const double index = t.number(row, query);
    if (index != static_cast<double>(row))
      throw core::InputError(source, "line " + std::to_string(io::SchemaTable::line(row)) + " column query",
                             "queries numbered 0, 1, 2, ... in order (found " + t.text(row, query) + ")");
    q.index = static_cast<int>(row);
    q.start = {t.number(row, start_x), t.number(row, start_y), radians(t.number(row, start_heading_deg))};
    q.goal = {t.number(row, goal_x), t.number(row, goal_y), radians(t.number(row, goal_heading_deg))};
    out.push_back(q);
  }
  if (out.empty()) throw core::InputError(source, "rows", "at least one query (query 0)");
  return out;
}

std::vector<Query> read_queries(const std::string& path) { return parse_queries(core::read_file(path), path); }

double hard_share(const std::vector<RatedQuery>& queries) {
  if (queries.empty()) return 0.0;
  const auto hard = std::count_if(queries.begin(), queries.end(), [](const RatedQuery& r) { return r.difficulty.hard(); });
  return static_cast<double>(hard) / static_cast<double>(queries.size());
}

}  // namespace safepath::problem
