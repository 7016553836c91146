#pragma once
// safepath: internal (the drivers' command lines, on CLI11; not installed)
// Shared by every driver in bench/: one-line errors and a non-zero exit.
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "safepath/gp/inference.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/core/progress.hpp"
#include "safepath/core/text.hpp"
#include "safepath/app/output_lock.hpp"
#include "safepath/core/sweep.hpp"

namespace safepath::app {

// Runs a driver body; any exception becomes "<program>: error: <what>" on one
// line and exit status 2 (usage errors too: see SAFEPATH_CLI_PARSE).
inline int guarded_main(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const core::UnitCheckDone& done) {  // --check-units said what it found (core/sweep.hpp)
    return done.status;
  } catch (const std::exception& e) {
    std::string msg = e.what();
    for (char& c : msg)
      if (c == '\n') c = ' ';
    std::cerr << program << ": error: " << msg << '\n';
    return 2;
  }
}

// A CLI11 check that a value (or each value of a list) is one of `names`;
// the error reads "--flag: 'value': one of the known <what>: a, b, c".
inline CLI::Validator one_of(const std::vector<std::string>& names, const std::string& what) {
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  return CLI::Validator(
      [names, what, known](std::string& value) -> std::string {
        for (const auto& n : names)
          if (n == value) return "";
        return "'" + value + "': one of the known " + what + ": " + known;
      },
      "one of " + known, what);  // --help shows the choices (scripts/cli_fuzz.py reads them)
}

// Range checks in the suite's words: the error reads "--flag: a whole number
// >= 1, found 0" (CLI11's own checks print their numeric limits, "0 to
// 1.797e+308"). CLI11 validates the text before converting it, so the value is
// parsed here: a whole-number check also rejects "1.5".
namespace detail {
inline std::string format_bound(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));  // 1000000, not 1e+06
  std::ostringstream s;
  s << v;
  return s.str();
}
inline CLI::Validator bounded(double lo, bool lo_open, double hi, bool hi_open, bool whole) {
  std::string expected = whole ? "a whole number" : "a number";
  if (std::isinf(hi))
    expected += (lo_open ? " > " : " >= ") + format_bound(lo);
  else
    expected += std::string(" in ") + (lo_open ? "(" : "[") + format_bound(lo) + ", " + format_bound(hi) + (hi_open ? ")" : "]");
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const double v = whole ? static_cast<double>(std::strtoll(begin, &end, 10)) : std::strtod(begin, &end);
        const bool parsed = !text.empty() && end == begin + text.size() && errno == 0 && std::isfinite(v);
        const bool inside = parsed && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
        return inside ? "" : expected + ", found '" + text + "'";
      },
      expected, "");
}
}  // namespace detail

inline CLI::Validator whole_at_least(long long lo) {
  return detail::bounded(static_cast<double>(lo), false, kInf, false, true);
}
inline CLI::Validator whole_in(long long lo, long long hi) {
  return detail::bounded(static_cast<double>(lo), false, static_cast<double>(hi), false, true);
}
inline CLI::Validator positive() { return detail::bounded(0.0, true, kInf, false, false); }
inline CLI::Validator non_negative() { return detail::bounded(0.0, false, kInf, false, false); }
// [lo, hi]: a threshold on values in [0, 1], say.
inline CLI::Validator number_in(double lo, double hi) { return detail::bounded(lo, false, hi, false, false); }
// A hull length the Mariner is Froude-scaled to, metres: [1, 1000]. The
// turning circle's simulated time grows as sqrt(L) (1e8 m takes 10 s, 1e19 m
// never ends) and below a metre the RK4 step no longer resolves the hull.
inline CLI::Validator hull_length() { return number_in(1, 1000); }
// (lo, hi]: a time step, say, that must be positive and at most hi.
inline CLI::Validator above_at_most(double lo, double hi) { return detail::bounded(lo, true, hi, false, false); }

// The bounds on every value that sets the amount of work (docs/design.md §5,
// Flags): each far beyond any study's use, so that a typo or a hostile value
// is refused in one line rather than run for hours. Metres bound radii,
// distances and spacings both ways: a spacing or a bin below the survey's
// 1 m sampling only multiplies the work.
inline constexpr long long kMaxIterations = 1000000;  // sampling planners' budget
inline constexpr double kMaxMetres = 1000;            // radii, distances, spacings, bins
inline constexpr double kMinSpacingM = 1;             // lane spacing, bin size
inline constexpr long long kMaxJobs = 256;            // jobs and threads
inline constexpr long long kMaxNeighbours = 500;      // Vecchia m, local k: O(n m^3)
inline constexpr long long kMaxDraws = 10000;         // posterior draws
inline constexpr double kMaxSeconds = 86400;          // simulated time
inline constexpr long long kMaxRepeats = 1000;        // timing repeats
inline CLI::Validator iterations() { return whole_in(1, kMaxIterations); }
inline CLI::Validator metres(bool zero_allowed = true) {
  return detail::bounded(0.0, !zero_allowed, kMaxMetres, false, false);
}
inline CLI::Validator spacing() { return number_in(kMinSpacingM, kMaxMetres); }
inline CLI::Validator jobs(long long lo = 1) { return whole_in(lo, kMaxJobs); }

// The rules every flag of every driver obeys (docs/design.md §5, Flags),
// applied by parse_command_line from each option's CLI11 type, so a driver
// (or a new one) cannot forget them:
//  - a UINT or INT is decimal digits (an INT may have a leading '-'): no '+',
//    no 0x, no leading zero (CLI11 would read "010" as octal 8 and "-1" into
//    an unsigned as 18446744073709551615), and it must fit 64 bits;
//  - a FLOAT is a finite number (no nan, inf or overflow such as 1e400);
//  - a list (a comma-separated or repeatable flag) has no empty item and no
//    item twice: a repeat would run its work twice and write its rows twice;
//  - a UINT list takes ranges "a-b" (expand_ranges), at most kMaxRangeItems;
//  - a range a flag shows in --help is checked, never clamped.
// Each breach is one line "<program>: error: <flag>: <what was expected>,
// found '<value>'" and exit 2.
inline const char* kFlagRules =
    "Every flag: a UINT is decimal digits, no sign; an INT may start with '-'; no leading zeros or 0x. "
    "A FLOAT is a finite number (no nan, inf). A list (TEXT ..., UINT ..., FLOAT ...: comma-separated or "
    "repeated) takes each item once: a repeated item is an error, never run twice. A UINT list also takes "
    "ranges: 1-3,9 is 1,2,3,9. Ranges are checked, never clamped. A bad value exits 2 with one line naming the flag.";

namespace detail {
// What is wrong with `text` as a whole number (empty if nothing): the shared
// spelling of UINT and INT, also used by the list parsers below.
inline std::string whole_text_problem(const std::string& text, bool may_be_negative) {
  const bool negative = !text.empty() && text[0] == '-';
  const std::string digits = negative ? text.substr(1) : text;
  const std::string expected = may_be_negative ? "a whole number (decimal digits" : "a whole number >= 0 (decimal digits, no sign";
  if (negative && !may_be_negative) return expected + "), found '" + text + "'";
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
    return expected + "), found '" + text + "'";
  if (digits.size() > 1 && digits[0] == '0') return expected + ", no leading zero), found '" + text + "'";
  errno = 0;
  char* end = nullptr;
  if (negative)
    (void)std::strtoll(text.c_str(), &end, 10);
  else
    (void)std::strtoull(text.c_str(), &end, 10);
  if (errno == ERANGE) return expected + ", at most 64 bits), found '" + text + "'";
  return "";
}
inline CLI::Validator whole_text(bool may_be_negative) {
  return CLI::Validator([may_be_negative](std::string& text) { return whole_text_problem(text, may_be_negative); }, "", "");
}
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool ok = !text.empty() && end == text.c_str() + text.size() && std::isfinite(v);
        return ok ? "" : "a finite number, found '" + text + "'";
      },
      "", "");
}
// The type CLI11 gave an option ("UINT", "FLOAT", "TEXT"), without the
// descriptions of its checks ("UINT:a whole number >= 1").
inline std::string base_type(const CLI::Option& o) {
  const std::string t = o.get_type_name();
  return t.substr(0, t.find(':'));
}
inline bool is_list(const CLI::Option& o) { return o.get_items_expected_max() > 1; }

// Adds the rules' checks to every option that takes a value, after the
// driver's own (so "-1" for a "whole number >= 1" reads as that range).
inline void add_shared_rules(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    if (o->get_items_expected_max() == 0) continue;  // a switch takes no value
    const std::string type = base_type(*o);
    if (type == "UINT" || type == "INT") o->check(whole_text(type == "INT"));
    if (type == "FLOAT") o->check(finite_number());
  }
}

// The values the command line gives comma-separated list flags, "--flag
// value" or "--flag=value": `visit(option, flag, value)` may rewrite them.
template <class Visit>
void for_each_list_value(CLI::App& app, std::vector<std::string>& args, Visit visit) {
  for (const CLI::Option* o : app.get_options()) {
    if (!is_list(*o) || o->get_delimiter() == '\0') continue;
    for (const std::string& name : o->get_lnames()) {
      const std::string flag = "--" + name;
      for (std::size_t i = 1; i < args.size(); ++i) {
        if (args[i] == flag && i + 1 < args.size()) {
          visit(*o, flag, args[++i]);
        } else if (args[i].rfind(flag + "=", 0) == 0) {
          std::string value = args[i].substr(flag.size() + 1);
          visit(*o, flag, value);
          args[i] = flag + "=" + value;
        }
      }
    }
  }
}

// Before parsing: no comma-separated list has an empty item ("1,,2", "1,").
// CLI11 drops empty items when it splits a list, so this reads the command
// line itself: a deleted item is more likely a slip than a wish.
inline void check_empty_items(CLI::App& app, std::vector<std::string>& args) {
  for_each_list_value(app, args, [](const CLI::Option& o, const std::string& flag, std::string& value) {
    const std::string d(1, o.get_delimiter());
    if (value.find(d + d) != std::string::npos || (value.size() > 1 && (value.front() == d[0] || value.back() == d[0])) ||
        value == d)
      throw CLI::ValidationError(flag, "a list without empty items, found '" + value + "'");
  });
}

// The most items one range of a whole-number list expands to: a study's
// seeds or a family's realisations, far beyond any run's (each is a unit of work).
inline constexpr std::uint64_t kMaxRangeItems = 1000;

// One item of a whole-number list as the items it stands for: "3" stays "3",
// a range "a-b" is a, a+1, ..., b. Text that is no range of whole numbers is
// returned as it is, for the rules to judge ("-5" is a sign, "x" no number).
inline std::vector<std::string> range_items(const std::string& flag, const std::string& item) {
  const std::size_t dash = item.find('-', 1);  // a leading '-' is a sign
  if (dash == std::string::npos) return {item};
  const std::string a = item.substr(0, dash), b = item.substr(dash + 1);
  if (!whole_text_problem(a, false).empty() || !whole_text_problem(b, false).empty()) return {item};
  const std::uint64_t first = std::stoull(a), last = std::stoull(b);
  if (last < first || last - first >= kMaxRangeItems)
    throw CLI::ValidationError(flag, "a range a-b with a <= b of at most " + std::to_string(kMaxRangeItems) +
                                         " items, found '" + item + "'");
  std::vector<std::string> out;
  // Counting items, not values: a loop on r <= last never ends at last = 2^64 - 1.
  for (std::uint64_t k = 0; k <= last - first; ++k) out.push_back(std::to_string(first + k));
  return out;
}

// Before parsing: every whole-number (UINT) list takes ranges, "1-3,9" =
// "1,2,3,9", so the seeds of every study and the realisations and seeds of
// make_scenarios and manifest are one kind of list, parsed one way.
inline void expand_ranges(CLI::App& app, std::vector<std::string>& args) {
  for_each_list_value(app, args, [](const CLI::Option& o, const std::string& flag, std::string& value) {
    if (base_type(o) != "UINT") return;
    const char d = o.get_delimiter();
    std::string expanded;
    std::size_t at = 0;
    while (at <= value.size()) {
      const std::size_t end = std::min(value.find(d, at), value.size());
      for (const std::string& item : range_items(flag, value.substr(at, end - at)))
        expanded += (expanded.empty() ? "" : std::string(1, d)) + item;
      at = end + 1;
    }
    value = expanded;
  });
}

// After parsing: no list has an empty item or an item twice. Numbers compare
// by value ("1" and "1.0" are one alpha), text by spelling.
inline void check_lists(CLI::App& app) {
  for (const CLI::Option* o : app.get_options()) {
    if (!is_list(*o) || o->count() == 0) continue;
    const std::string type = base_type(*o);
    const bool numeric = type == "UINT" || type == "INT" || type == "FLOAT";
    std::set<std::string> seen;
    std::set<long double> seen_values;
    for (const std::string& item : o->results()) {
      if (item.empty()) throw CLI::ValidationError(o->get_name(), "a list without empty items, found ''");
      const bool fresh = numeric ? seen_values.insert(std::strtold(item.c_str(), nullptr)).second : seen.insert(item).second;
      if (!fresh) throw CLI::ValidationError(o->get_name(), "each item once, found '" + item + "' twice");
    }
  }
}
// CLI11's "Could not convert: --turns = 99999999999" (text the rules
// passed but the flag's C++ type cannot hold, such as a whole number beyond
// an int) in the suite's words: the flag, what was expected, the value.
inline std::string in_suite_words(CLI::App& app, const std::string& message) {
  const std::string head = "Could not convert: ";
  const std::size_t eq = message.find(" = ");
  if (message.rfind(head, 0) != 0 || eq == std::string::npos) return message;
  const std::string flag = message.substr(head.size(), eq - head.size()), value = message.substr(eq + 3);
  const CLI::Option* o = app.get_option_no_throw(flag);
  const std::string type = o ? base_type(*o) : "";
  const std::string expected = type == "INT" || type == "UINT" ? "a whole number the flag can hold (32 bits at most)"
                                                                : "a value of the flag's type " + type;
  return flag + ": " + expected + ", found '" + value + "'";
}
}  // namespace detail

// Items of a list flag whose items are parsed here rather than by CLI11
// (kernel expressions): InputError on an item twice.
// `key` gives what makes two items the same (a kernel's canonical name, say).
template <class T, class Key>
void check_distinct(const std::string& flag, const std::vector<T>& items, Key key) {
  std::set<decltype(key(items.front()))> seen;
  for (const T& item : items)
    if (!seen.insert(key(item)).second)
      throw core::InputError(flag, "'" + std::string(key(item)) + "'", "each item once (it is in the list twice)");
}

// A pose flag: "x,y" or "x,y,heading_deg" (metres and degrees); the heading
// is nullopt when not given. Anything else: core::InputError naming `flag`.
struct PoseArg {
  double x = 0, y = 0;
  std::optional<double> heading_deg;
};
inline PoseArg parse_pose(const std::string& text, const std::string& flag) {
  const auto refuse = [&] {
    return core::InputError(flag, "value '" + text + "'", "x,y or x,y,heading_deg (numbers, metres and degrees)");
  };
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    std::size_t used = 0;
    double d = 0;
    try {
      d = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(d)) throw refuse();
    v.push_back(d);
  }
  if (v.size() != 2 && v.size() != 3) throw refuse();
  return {v[0], v[1], v.size() == 3 ? std::optional<double>(v[2]) : std::nullopt};
}

// A list of kernels (gp::split_kernel_list: commas inside an expression's
// parentheses do not separate) in which no kernel appears twice, by the
// name it has in CSVs and file names. An empty list only where `may_be_empty` (no snapshots,
// say): a study of no kernels would write empty tables and exit 0.
inline std::vector<std::string> kernel_list(const std::string& text, const std::string& flag, bool may_be_empty = false) {
  std::vector<std::string> items = gp::split_kernel_list(text, flag);
  if (items.empty() && !may_be_empty) throw core::InputError(flag, "'" + text + "'", "at least one kernel");
  check_distinct(flag, gp::parse_kernel_list(text, flag), [](const gp::KernelInfo& k) { return k.name; });
  return items;
}

// The sweep flags of the studies (core/sweep.hpp): --shard i/N, --merge and
// --list-units. sweep() turns them into a Sweep once the line is parsed.
struct SweepFlags {
  std::string shard;
  bool merge = false;
  bool list_units = false;
  bool check_units = false;
  std::string units_record;

  void add_to(CLI::App& app) {
    app.add_option("--shard", shard,
                   "Run only units i, i+N, i+2N, ... of the study's ordered list into units/, and write no CSV "
                   "(i/N, 0 <= i < N; N = the unit count runs one unit)");
    app.add_flag("--merge", merge,
                 "Compute nothing: assemble the CSVs and tables from the saved units, which must all be there");
    app.add_flag("--list-units", list_units, "Print the study's units, one 'index key' line each, and exit");
    app.add_flag("--check-units", check_units,
                 "Compute and write nothing: print every unit saved under other settings than these (or not saved), "
                 "one line each; exit 1 if any, else 0");
    app.add_option("--units-record", units_record,
                   "With --check-units: a manifest.json whose recorded units stand in for a units folder that holds none");
  }
  core::Sweep sweep() const {
    if (merge && !shard.empty()) throw core::InputError("--merge", "with --shard", "one of the two: a shard runs units, a merge assembles them");
    if (list_units && (merge || !shard.empty()))
      throw core::InputError("--list-units", "with --shard or --merge", "alone: it lists every unit of the study");
    if (check_units && (merge || list_units || !shard.empty()))
      throw core::InputError("--check-units", "with --shard, --merge or --list-units", "alone: it checks every unit of the study");
    if (!units_record.empty() && !check_units)
      throw core::InputError("--units-record", "without --check-units", "--check-units as well");
    core::Sweep s = shard.empty() ? core::Sweep{} : core::parse_shard(shard);
    s.merge_only = merge || check_units;
    s.check_only = check_units;
    if (check_units) core::start_unit_check(units_record);
    return s;
  }
};

// The output lock of a study run (app/output_lock.hpp): none for --check-units
// (it writes nothing), shared for a shard (shards of one study run side by
// side, each writing its own units), exclusive for a run that assembles.
inline void lock_output(std::optional<OutputLock>& lock, const core::Sweep& sweep, const std::string& dir,
                        const std::string& program) {
  if (sweep.check_only) return;
  lock.emplace(dir, program, sweep.assembles() ? OutputLock::Mode::Exclusive : OutputLock::Mode::Shared);
}

// What a study driver hands run_study: its units, its run, its tables.
struct StudyDriver {
  std::function<std::vector<std::string>()> units;  // the units' keys in the study's order (--list-units)
  std::function<int()> run;                         // computes; returns the number of units computed
  std::function<void()> write_tables;               // from the assembled CSVs
  std::string outputs;                              // what a whole run leaves, for its last line
};

// The run sequence every study driver shares: --list-units prints the units
// and stops; the output folder is locked (shared by a shard, exclusive
// otherwise) until the end; --tables-only writes the tables from the CSVs
// already there; else the units are computed and, unless this run is one
// shard, the tables are written. One line on stderr says what was computed,
// in how long, and where.
inline int run_study(const char* program, const SweepFlags& flags, const core::Sweep& sweep,
                     const std::string& out_dir, bool tables_only, const StudyDriver& d) {
  if (flags.list_units) {
    const auto keys = d.units();
    for (std::size_t i = 0; i < keys.size(); ++i) std::cout << i << ' ' << keys[i] << '\n';
    return 0;
  }
  std::optional<OutputLock> lock;  // held until the run ends
  lock_output(lock, sweep, out_dir, program);
  if (tables_only) {  // the assembled CSVs are the study's results; the tables are read off them
    d.write_tables();
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const int computed = d.run();
  if (!sweep.assembles()) {
    std::cerr << program << ": shard " << flags.shard << ": " << computed << " units computed in "
              << core::format_duration(core::seconds_since(t0)) << " into " << out_dir << "/units/\n";
    return 0;
  }
  d.write_tables();
  std::cerr << program << ": " << computed << " units computed in " << core::format_duration(core::seconds_since(t0))
            << "; " << d.outputs << "\n";
  return 0;
}

// How the GP conditions on its data (gp/inference.hpp): --inference,
// --neighbours, --ordering, --ordering-seed. options() once the line is parsed.
struct InferenceFlags {
  std::string method = "exact", ordering = "maxmin";
  gp::VecchiaOptions vecchia;

  void add_to(CLI::App& app) {
    app.add_option("--inference", method,
                   "exact (the paper's: a Cholesky factor of all observations) or vecchia (each observation "
                   "conditioned on its --neighbours nearest earlier ones, predictions on the nearest observations)")
        ->capture_default_str()
        ->check(one_of({"exact", "vecchia"}, "inference methods"));
    app.add_option("--neighbours", vecchia.neighbours, "With --inference vecchia: m, the size of each conditioning set")
        ->capture_default_str()
        ->check(whole_in(1, kMaxNeighbours));
    app.add_option("--ordering", ordering,
                   "With --inference vecchia: maxmin (each next observation the farthest from those before it) or "
                   "random")
        ->capture_default_str()
        ->check(one_of({"maxmin", "random"}, "orderings"));
    app.add_option("--ordering-seed", vecchia.seed, "With --ordering random: its seed")->capture_default_str();
  }
  gp::InferenceOptions options() const {
    gp::InferenceOptions o;
    o.method = gp::parse_inference(method, "--inference");
    o.vecchia = vecchia;
    o.vecchia.ordering = gp::parse_ordering(ordering, "--ordering");
    return o;
  }
};

// Parses the command line: -1 to go on, else the exit status. --help exits 0
// (its footer states the shared rules above); a usage error (unknown flag, a value a CLI11 check rejects) is one line
// "<program>: error: <flag>: <what>" and exit 2, like every other bad input.
inline int parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    detail::add_shared_rules(app);
    app.footer(kFlagRules);
    std::vector<std::string> args(argv, argv + argc);
    detail::check_empty_items(app, args);
    detail::expand_ranges(app, args);
    std::vector<const char*> given;
    for (const std::string& a : args) given.push_back(a.c_str());
    app.parse(static_cast<int>(given.size()), given.data());
    detail::check_lists(app);
    return -1;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all
    std::string program = argc > 0 ? argv[0] : "safepath";
    program = program.substr(program.find_last_of('/') + 1);
    std::string msg = detail::in_suite_words(app, e.what());
    for (char& c : msg)
      if (c == '\n') c = ' ';
    std::cerr << program << ": error: " << msg << " (see --help)\n";
    return 2;
  }
}

}  // namespace safepath::app

// Drop-in for CLI11_PARSE with the suite's exit status and one-line message.
// (The parameters are not named `app`: that would also replace the namespace below.)
#define SAFEPATH_CLI_PARSE(cli_app, cli_argc, cli_argv)                                            \
  do {                                                                                             \
    const int safepath_cli_status_ = ::safepath::app::parse_command_line(cli_app, cli_argc, cli_argv); \
    if (safepath_cli_status_ >= 0) return safepath_cli_status_;                                    \
  } while (0)
