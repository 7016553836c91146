#include "safepath/plan/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "safepath/core/math.hpp"
#include "safepath/core/error.hpp"
#include "safepath/plan/path_objective.hpp"

namespace safepath::plan {
namespace {

struct Entry {
  std::string name;
  std::string title;
  std::string description;
  PlannerFactory make;
};

// The planners.def list, then whatever register_planner added; locked since
// a program may register while study threads look planners up.
struct Registry {
  std::mutex mutex;
  std::vector<Entry> entries = {
#define SAFEPATH_PLANNER(id, title, description) {#id, title, description, &planners::make_##id},
#include "safepath/plan/planners.def"
#undef SAFEPATH_PLANNER
  };
};

Registry& registry() {
  static Registry r;
  return r;
}

const Entry* find(const std::vector<Entry>& entries, const std::string& name) {
  for (const auto& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

std::string known_names(const std::vector<Entry>& entries) {
  std::string known;
  for (const auto& e : entries) known += (known.empty() ? "" : ", ") + e.name;
  return known;
}

[[noreturn]] void unknown(const std::vector<Entry>& entries, const std::string& name, const std::string& flag) {
  throw core::InputError(flag, "'" + name + "'", "one of the registered planners: " + known_names(entries));
}

}  // namespace

double Planner::search_cost(const CostField& cost, const Path& path, double alpha, const PlannerSettings&) const {
  return polyline_search_cost(cost, path, alpha);
}

double polyline_search_cost(const CostField& cost, const Path& path, double alpha, double spacing_m) {
  const PathObjective objective(alpha);
  const field::Field& f = cost.dilated();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const field::Point a = path[i - 1], b = path[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const long steps = segment_steps(len, spacing_m);
    for (long k = 0; k < steps; ++k) {
      const double t = (static_cast<double>(k) + 0.5) / steps;
      if (cost.is_obstacle(f.col_of(a.x + t * (b.x - a.x)), f.row_of(a.y + t * (b.y - a.y))))
        return kInf;
    }
  }
  const PolylineIntegral p = PathObjective::polyline(path, f, spacing_m);
  return objective.cost(p.length_m, p.chi);
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
  PlannerFactory make;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    const Entry* e = find(r.entries, name);
    if (!e) unknown(r.entries, name, "planner");
    make = e->make;
  }
  return make();
}

std::vector<std::string> planner_names() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& e : r.entries) names.push_back(e.name);
  return names;
}

std::string planner_title(const std::string& name) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const Entry* e = find(r.entries, name);
  return e ? e->title : name;
}

std::string planner_description(const std::string& name) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const Entry* e = find(r.entries, name);
  if (!e) unknown(r.entries, name, "planner");
  return e->description;
}

void check_planners(const std::vector<std::string>& names, const std::string& flag) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& n : names)
    if (!find(r.entries, n)) unknown(r.entries, n, flag);
}

PlanResult plan_path(const std::string& name, const CostField& cost, const Pose& start, const Pose& goal,
                     double alpha, const PlannerSettings& settings) {
  return make_planner(name)->plan(cost, start, goal, alpha, settings);
}

bool register_planner(const std::string& name, const std::string& title, const std::string& description,
                      PlannerFactory make) {
  bool identifier = !name.empty();
  for (const char c : name) identifier = identifier && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_');
  if (!identifier) throw std::invalid_argument("register_planner: '" + name + "' is not a name of [a-z0-9_]");
  if (!make) throw std::invalid_argument("register_planner: '" + name + "' has no factory");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (find(r.entries, name)) throw std::invalid_argument("register_planner: the name '" + name + "' is taken");
  r.entries.push_back({name, title.empty() ? name : title, description, std::move(make)});
  return true;
}

}  // namespace safepath::plan
