#include "safepath/study/report/ompl_benchmark_log.hpp"

#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/plan/plan_result.hpp"
#include "safepath/study/schema/paths.hpp"
#include "safepath/vessel/simulator.hpp"

namespace safepath::study {

namespace {

namespace fs = std::filesystem;
using OmplStatus = ompl::base::PlannerStatus;

// Columns that say which run a row belongs to; every other column is a value.
const char* kNotRun = "not_run";  // the executed status of a plan that found no path

// The planners' statuses in OMPL's words, so Planner Arena's status charts
// mean what they mean for OMPL's own planners. An iteration budget is the
// analogue of OMPL's time limit; an exhausted search space has no OMPL
// counterpart and is ABORT ("did not find a solution for some other reason").
OmplStatus::StatusType ompl_status(plan::PlanStatus s) {
  switch (s) {
    case plan::PlanStatus::Solved: return OmplStatus::EXACT_SOLUTION;
    case plan::PlanStatus::NoPath: return OmplStatus::ABORT;
    case plan::PlanStatus::BudgetExhausted: return OmplStatus::TIMEOUT;
  }
  return OmplStatus::UNKNOWN;
}

// Every spelling to_string gives an enum's values, in order: enum values are
// consecutive from 0 and to_string says "unknown" past the last, so a status
// added to the planners or the simulator is picked up here unchanged.
template <class Enum>
std::vector<std::string> spellings() {
  std::vector<std::string> names;
  for (int i = 0;; ++i) {
    std::string name = to_string(static_cast<Enum>(i));
    if (name == "unknown") return names;
    names.push_back(std::move(name));
  }
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// "planned length_m" → "planned length m": OMPL's property names are words;
// the statistics script joins them back with '_'.
std::string words(std::string name) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

// Experiment names and file stems are one token of safe characters.
std::string token(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return s;
}

struct Cursor {
  const io::TextTable& table;
  std::size_t row;
  std::string where() const { return "row " + std::to_string(row + 1); }
  const std::string& cell(std::size_t col) const { return table.rows[row][col]; }
  [[noreturn]] void fail(const std::string& field, const std::string& expected) const {
    throw core::InputError(table.source, where() + " " + field, expected);
  }
  // A numeric cell as the log carries it: the CSV text itself (exact), or
  // empty for nan/inf, which OMPL's script stores as NULL.
  std::string number(std::size_t col) const {
    const std::string& text = cell(col);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size())
      fail("column '" + table.columns[col] + "'", "a number, found '" + text + "'");
    return std::isfinite(v) ? text : std::string();
  }
};

using Properties = std::map<std::string, std::string>;  // sorted, as OMPL writes them

struct Run {
  std::string seed;
  Properties properties;
  bool planned = false, executed = false, timed = false;
};
struct Planner {
  std::string name;
  std::vector<Run> runs;
};
struct Experiment {
  std::string scenario, alpha;
  std::vector<Planner> planners;
  double total_s = 0;
};

// Where a run's key (scenario, planner, alpha, seed) is in a table whose
// schema's first columns are that key, as in paths.csv and paths_timing.csv.
std::vector<std::size_t> key_columns(const std::vector<std::size_t>& at) {
  static_assert(schema::paths::scenario == 0 && schema::paths::seed == 3 && schema::paths_timing::scenario == 0 &&
                    schema::paths_timing::seed == 3,
                "both schemas begin with the run's key");
  return {at.begin(), at.begin() + 4};
}

class Builder {
 public:
  Run& run(const Cursor& at, const std::vector<std::size_t>& keys, bool create) {
    const std::string& scenario = at.cell(keys[0]);
    const std::string& planner = at.cell(keys[1]);
    const std::string& alpha = at.cell(keys[2]);
    const std::string& seed = at.cell(keys[3]);
    if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos)
      at.fail("column 'seed'", "a whole number, found '" + seed + "'");
    at.number(keys[2]);
    const std::string name = token(scenario) + "_alpha" + token(alpha);
    auto e = index_.find(name);
    if (e == index_.end()) {
      if (!create) at.fail("(" + describe(scenario, planner, alpha, seed) + ")", "a run that paths.csv has");
      const auto& other = scenario_of_.emplace(token(scenario), scenario).first->second;
      if (other != scenario)
        at.fail("column 'scenario'", "scenario ids that stay distinct as file names ('" + other + "' and '" +
                                         scenario + "' both become '" + token(scenario) + "')");
      e = index_.emplace(name, experiments_.size()).first;
      experiments_.push_back({scenario, alpha, {}, 0});
      names_.push_back(name);
    }
    Experiment& ex = experiments_[e->second];
    auto p = std::find_if(ex.planners.begin(), ex.planners.end(), [&](const Planner& x) { return x.name == planner; });
    if (p == ex.planners.end()) {
      if (!create) at.fail("(" + describe(scenario, planner, alpha, seed) + ")", "a run that paths.csv has");
      ex.planners.push_back({planner, {}});
      p = ex.planners.end() - 1;
    }
    auto r = std::find_if(p->runs.begin(), p->runs.end(), [&](const Run& x) { return x.seed == seed; });
    if (r == p->runs.end()) {
      if (!create) at.fail("(" + describe(scenario, planner, alpha, seed) + ")", "a run that paths.csv has");
      p->runs.push_back({seed, {{"run seed INTEGER", seed}}, false, false, false});
      r = p->runs.end() - 1;
    }
    last_ = &ex;
    return *r;
  }
  Experiment& last() { return *last_; }
  std::vector<Experiment>& experiments() { return experiments_; }
  const std::string& name(std::size_t i) const { return names_[i]; }

  static std::string describe(const std::string& s, const std::string& p, const std::string& a, const std::string& seed) {
    return "scenario " + s + ", planner " + p + ", alpha " + a + ", seed " + seed;
  }

 private:
  std::vector<Experiment> experiments_;
  std::vector<std::string> names_;
  std::map<std::string, std::size_t> index_;
  std::map<std::string, std::string> scenario_of_;
  Experiment* last_ = nullptr;
};

void add_paths(Builder& b, const io::TextTable& paths, const std::vector<std::string>& follow_statuses) {
  const std::vector<std::size_t> at = io::schema_columns(paths, schema::paths::schema());
  const auto keys = key_columns(at);
  const std::size_t phase = at[schema::paths::phase], status = at[schema::paths::status];
  const std::vector<std::string> plan_statuses = spellings<plan::PlanStatus>();
  for (std::size_t i = 0; i < paths.rows.size(); ++i) {
    const Cursor at{paths, i};
    Run& run = b.run(at, keys, true);
    const std::string& ph = at.cell(phase);
    const std::string& st = at.cell(status);
    if (ph != "planned" && ph != "executed") at.fail("column 'phase'", "planned or executed, found '" + ph + "'");
    bool& seen = ph == "planned" ? run.planned : run.executed;
    if (seen) at.fail("column 'phase'", "one " + ph + " row per run, found a second");
    seen = true;
    for (std::size_t c = 0; c < paths.columns.size(); ++c)
      if (c != phase && c != status && std::find(keys.begin(), keys.end(), c) == keys.end())
        run.properties[ph + " " + words(paths.columns[c]) + " REAL"] = at.number(c);
    if (ph == "planned") {
      const auto s = std::find(plan_statuses.begin(), plan_statuses.end(), st);
      if (s == plan_statuses.end())
        at.fail("column 'status'", "a planner status (" + join(plan_statuses, ", ") + "), found '" + st + "'");
      const auto ps = static_cast<plan::PlanStatus>(s - plan_statuses.begin());
      run.properties["status ENUM"] = std::to_string(static_cast<int>(ompl_status(ps)));
      run.properties["solved BOOLEAN"] = ps == plan::PlanStatus::Solved ? "1" : "0";
    } else {
      const auto s = std::find(follow_statuses.begin(), follow_statuses.end(), st);
      if (s == follow_statuses.end())
        at.fail("column 'status'", "a vessel status (" + join(follow_statuses, ", ") + "), found '" + st + "'");
      run.properties["executed status ENUM"] = std::to_string(s - follow_statuses.begin());
    }
  }
}

void add_timing(Builder& b, const io::TextTable& timing) {
  const std::vector<std::size_t> at = io::schema_columns(timing, schema::paths_timing::schema());
  const auto keys = key_columns(at);
  const std::size_t plan_s = at[schema::paths_timing::plan_s];
  for (std::size_t i = 0; i < timing.rows.size(); ++i) {
    const Cursor at{timing, i};
    Run& run = b.run(at, keys, false);
    if (run.timed) at.fail("(seed " + run.seed + ")", "one timing row per run, found a second");
    run.timed = true;
    for (std::size_t c = 0; c < timing.columns.size(); ++c) {
      if (std::find(keys.begin(), keys.end(), c) != keys.end()) continue;
      const std::string v = at.number(c);
      run.properties[c == plan_s ? std::string("time REAL") : words(timing.columns[c]) + " REAL"] = v;
      if (!v.empty()) b.last().total_s += std::strtod(v.c_str(), nullptr);
    }
  }
}

std::string log_text(const Experiment& e, const std::string& name, const std::vector<std::string>& follow_statuses) {
  std::size_t runs = 0;
  std::vector<std::string> planners, seeds;
  for (const auto& p : e.planners) {
    planners.push_back(p.name);
    runs = std::max(runs, p.runs.size());
    for (const auto& r : p.runs)
      if (std::find(seeds.begin(), seeds.end(), r.seed) == seeds.end()) seeds.push_back(r.seed);
  }
  std::ostringstream out;
  // The header of OMPL 1.5.2's Benchmark::saveResultsToStream, field by field.
  // Debian's ompl/config.h leaves OMPL_VERSION empty; the numbers are set.
  out << "OMPL version " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.' << OMPL_PATCH_VERSION << "\n";
  out << "Experiment " << name << "\n";
  out << "2 experiment properties\n";
  out << "alpha REAL = " << e.alpha << "\n";
  out << "scenario TEXT = " << e.scenario << "\n";
  out << "Running on UNKNOWN\n";
  out << "Starting at 1970-01-01 00:00:00\n";
  out << "<<<|\nsafepath path study (paths.csv, paths_timing.csv): scenario " << e.scenario << ", alpha " << e.alpha
      << "; planners " << join(planners, ", ") << "; seeds " << join(seeds, ", ") << "\n|>>>\n";
  out << "<<<|\n|>>>\n";  // CPU info: not recorded by the study
  out << seeds.front() << " is the random seed\n";
  out << "0 seconds per run\n0 MB per run\n";
  out << runs << " runs per planner\n";
  out << io::format_number(e.total_s) << " seconds spent to collect the data\n";
  out << "2 enum types\nstatus";
  for (int i = 0; i < OmplStatus::TYPE_COUNT; ++i)
    out << '|' << OmplStatus(static_cast<OmplStatus::StatusType>(i)).asString();
  out << "\nexecuted_status|" << join(follow_statuses, "|") << "\n";
  out << e.planners.size() << " planners\n";
  for (const auto& p : e.planners) {
    std::set<std::string> names;
    for (const auto& r : p.runs)
      for (const auto& kv : r.properties) names.insert(kv.first);
    out << p.name << "\n0 common properties\n" << names.size() << " properties for each run\n";
    for (const auto& n : names) out << n << "\n";
    out << p.runs.size() << " runs\n";
    for (const auto& r : p.runs) {
      for (const auto& n : names) {
        const auto it = r.properties.find(n);
        out << (it == r.properties.end() ? "" : it->second) << "; ";
      }
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

}  // namespace

std::vector<OmplBenchmarkLog> ompl_benchmark_logs(const io::TextTable& paths, const io::TextTable& timing) {
  std::vector<std::string> follow_statuses = spellings<vessel::FollowStatus>();
  follow_statuses.push_back(kNotRun);
  Builder b;
  add_paths(b, paths, follow_statuses);
  add_timing(b, timing);
  std::vector<OmplBenchmarkLog> logs;
  for (std::size_t i = 0; i < b.experiments().size(); ++i) {
    const Experiment& e = b.experiments()[i];
    for (const auto& p : e.planners)
      for (const auto& r : p.runs) {
        const std::string who = "(" + Builder::describe(e.scenario, p.name, e.alpha, r.seed) + ")";
        if (!r.planned || !r.executed)
          throw core::InputError(paths.source, who, std::string("a planned and an executed row, found no ") +
                                                      (r.planned ? "executed" : "planned") + " row");
        if (!r.timed) throw core::InputError(timing.source, who, "a timing row for every run of paths.csv");
      }
    logs.push_back({b.name(i), log_text(e, b.name(i), follow_statuses)});
  }
  return logs;
}

std::vector<std::string> write_ompl_benchmark_logs(const std::string& paths_csv, const std::string& timing_csv,
                                                   const std::string& out_dir) {
  const io::TextTable paths = io::read_text_csv(paths_csv);  // first, so a missing folder names paths.csv
  const auto logs = ompl_benchmark_logs(paths, io::read_text_csv(timing_csv));
  std::vector<std::string> written;
  for (const auto& log : logs) {
    written.push_back(out_dir + "/" + log.experiment + ".log");
    core::write_file_atomically(written.back(), log.text);
  }
  // A log of an experiment the rows no longer have would reach the database.
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out_dir, ec)) {
    const fs::path& f = entry.path();
    if (f.extension() == ".log" &&
        std::find(written.begin(), written.end(), out_dir + "/" + f.filename().string()) == written.end())
      fs::remove(f, ec);
  }
  return written;
}

}  // namespace safepath::study
