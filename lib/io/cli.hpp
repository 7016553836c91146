#pragma once
// Shared by every driver in bench/: one-line errors and a non-zero exit.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "safepath/gp/inference.hpp"
#include "safepath/io/error.hpp"
#include "safepath/io/sweep.hpp"

namespace safepath::io {

// Runs a driver body; any exception becomes "<program>: error: <what>" on one
// line and exit status 2 (usage errors too: see SAFEPATH_CLI_PARSE).
inline int guarded_main(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UnitCheckDone& done) {  // --check-units said what it found (io/sweep.hpp)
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
      "", what);
}

// Range checks in the suite's words: the error reads "--flag: a whole number
// >= 1, found 0" (CLI11's own checks print their numeric limits, "0 to
// 1.797e+308"). CLI11 validates the text before converting it, so the value is
// parsed here: a whole-number check also rejects "1.5".
namespace detail {
inline std::string format_bound(double v) {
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
  return detail::bounded(static_cast<double>(lo), false, INFINITY, false, true);
}
inline CLI::Validator whole_in(long long lo, long long hi) {
  return detail::bounded(static_cast<double>(lo), false, static_cast<double>(hi), false, true);
}
inline CLI::Validator positive() { return detail::bounded(0.0, true, INFINITY, false, false); }
inline CLI::Validator non_negative() { return detail::bounded(0.0, false, INFINITY, false, false); }
// (lo, hi]: a time step, say, that must be positive and at most hi.
inline CLI::Validator above_at_most(double lo, double hi) { return detail::bounded(lo, true, hi, false, false); }

// The sweep flags of the studies (io/sweep.hpp): --shard i/N, --merge and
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
  Sweep sweep() const {
    if (merge && !shard.empty()) throw InputError("--merge", "with --shard", "one of the two: a shard runs units, a merge assembles them");
    if (list_units && (merge || !shard.empty()))
      throw InputError("--list-units", "with --shard or --merge", "alone: it lists every unit of the study");
    if (check_units && (merge || list_units || !shard.empty()))
      throw InputError("--check-units", "with --shard, --merge or --list-units", "alone: it checks every unit of the study");
    if (!units_record.empty() && !check_units)
      throw InputError("--units-record", "without --check-units", "--check-units as well");
    Sweep s = shard.empty() ? Sweep{} : parse_shard(shard);
    s.merge_only = merge || check_units;
    s.check_only = check_units;
    if (check_units) start_unit_check(units_record);
    return s;
  }
};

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
        ->check(whole_at_least(1));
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

// Parses the command line: -1 to go on, else the exit status. --help exits 0;
// a usage error (unknown flag, a value a CLI11 check rejects) is one line
// "<program>: error: <flag>: <what>" and exit 2, like every other bad input.
inline int parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all
    std::string program = argc > 0 ? argv[0] : "safepath";
    program = program.substr(program.find_last_of('/') + 1);
    std::string msg = e.what();
    for (char& c : msg)
      if (c == '\n') c = ' ';
    std::cerr << program << ": error: " << msg << " (see --help)\n";
    return 2;
  }
}

}  // namespace safepath::io

// Drop-in for CLI11_PARSE with the suite's exit status and one-line message.
#define SAFEPATH_CLI_PARSE(app, argc, argv)                                            \
  do {                                                                                 \
    const int safepath_cli_status_ = ::safepath::io::parse_command_line(app, argc, argv); \
    if (safepath_cli_status_ >= 0) return safepath_cli_status_;                        \
  } while (0)
