#pragma once
// The start–goal queries of a field (docs/design.md §4.1, Queries): the
// planning problems the studies pose on it, each labelled with what the
// straight line, with no survey and no model, misses on the truth. Grid
// path-finding benchmarks ship many labelled queries with every map for the
// same reason: one query per map is often solved by the trivial path.
//
// Query 0 is the scenario's own start and goal (the paper's corner-to-corner
// problem, on which the paper's figures stay). Queries 1..count-1 are drawn
// from the field's seed (query_seed) by this rule, in order:
//   - start and goal at cell centres drawn uniformly over the field less an
//     edge inset (query 0's 10 m), at least min_separation_share of the
//     field's shorter side apart (128 m on 256 m: long enough that the
//     objective, not the endpoints, decides the path);
//   - both outside the dilated truth's obstacles and joined on it (A* on the
//     dilated truth, the oracle, finds a path);
//   - kept if hard; an easy one only while fewer than
//     count - ceil(hard_share * count) easy queries are kept (query 0
//     counts), so at least half the queries are hard wherever
//     count * draws_per_query candidates hold enough hard ones; past that
//     budget easy ones fill the rest (an obstacle-free, smooth field has few);
//   - ordered so that every prefix keeps the set's hard share (at least
//     hard_share) where the set allows: after query 0 the next is hard while
//     fewer than ceil(share * k) of the first k are (each kind in draw order),
//     so a study that takes the first q queries gets its share of the hard ones.
// Every quantity is a pure function of the truth and the seed, so a field's
// queries regenerate byte for byte.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/core/math.hpp"
#include "safepath/field/field.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/problem/truth_score.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/core/settings.hpp"

namespace safepath::problem {

struct Query {
  int index = 0;  // 0: the scenario's own start and goal
  field::Pose start, goal;
};

// The straight start–goal line held to the truth by the one scorer, against
// the oracle (A* on the dilated truth at the rules' alpha). Both costs are the
// polyline form of l + alpha * chi on the dilated truth (plan::polyline_search_cost,
// infinite through an obstacle there), the form executed tracks are held to,
// so the straight line can undercut the oracle's grid path slightly (regret < 0).
struct Difficulty {
  std::string straight_safety;             // "safe", "margin" or "unsafe"
  double straight_cost = kNaN;
  double oracle_cost = kNaN;
  double straight_relative_regret = kNaN;  // (straight - oracle) / oracle; inf through an obstacle
  double oracle_detour = kNaN;             // the oracle path's length over the straight distance
  // Hard: the straight line is not good (unsafe, margin, or above kRegretGoal).
  bool hard() const { return !is_good(straight_safety, straight_relative_regret); }
};

struct RatedQuery {
  Query query;
  Difficulty difficulty;
};

struct QueryRules {
  int count = 16;                      // queries a field carries, query 0 included
  double edge_inset_m = 10.0;          // endpoints at least this far in from every edge
  double min_separation_share = 0.5;   // start-goal distance >= this x the field's shorter side
  double hard_share = 0.5;             // the share of hard queries the draw aims for
  int draws_per_query = 20;            // candidate pairs drawn at most: count x this
  double alpha = plan::kHeadlineAlpha; // the objective the difficulty is judged at
};

template <class V, class S>
core::if_settings<S, QueryRules> describe(V& v, S& c) {
  v.setting("count", c.count, "queries a field carries, query 0 included");
  v.setting("edge_inset_m", c.edge_inset_m, "endpoints' least distance from every edge, m");
  v.setting("min_separation_share", c.min_separation_share, "start-goal distance as a share of the shorter side");
  v.setting("hard_share", c.hard_share, "the share of hard queries the draw aims for");
  v.setting("draws_per_query", c.draws_per_query, "candidate pairs drawn at most per query");
  v.setting("alpha", c.alpha, "the objective the difficulty is judged at");
}

// Throws core::InputError naming `flag` for a rule out of range.
void check_rules(const QueryRules& rules, const std::string& flag = "query rules");

// The seed a field's queries are drawn from: a family realisation's (family
// seed and realisation number), else a hash of the field's id.
std::uint64_t query_seed(const scenario::Scenario& s);

// How tables name the field: "a#3", or a fixed field's id.
std::string field_name(const scenario::Scenario& s);

// The problem check, before any work: the query's start and goal inside the
// field, outside the dilated truth's obstacles, and joined there. Throws
// core::InputError naming the field (its grid file) and the query, else
// returns its difficulty.
Difficulty rate_query(const scenario::Scenario& s, const plan::CostField& truth_cost, const Query& q,
                      double alpha = plan::kHeadlineAlpha);

// Query 0 and the drawn ones, rated (the rule above). Throws as rate_query
// when query 0 is no safe-path problem on the truth.
std::vector<RatedQuery> draw_queries(const scenario::Scenario& s, const QueryRules& rules = {});

// Where a committed field's queries live: beside its grid, <grid stem>.queries.csv
// (scenarios/a.queries.csv, scenarios/real/volcano.queries.csv). Empty for a
// generated realisation (r >= 2): its queries are drawn, as its grid is generated.
std::string queries_path(const scenario::Scenario& s);

// The field's queries: its queries file when there is one (a user's may be
// written by hand: only index and poses are read, the difficulty is rated
// anew), else draw_queries. Every query passes the problem check.
std::vector<RatedQuery> field_queries(const scenario::Scenario& s, const QueryRules& rules = {});

// The queries file's text (queries.csv's schema, below) and its reader;
// errors name the file, the line and the column.
std::string queries_csv(const std::vector<RatedQuery>& queries);
std::vector<Query> read_queries(const std::string& path);
std::vector<Query> parse_queries(const std::string& text, const std::string& source);

// The share of hard queries (0 for none).
double hard_share(const std::vector<RatedQuery>& queries);

}  // namespace safepath::problem
