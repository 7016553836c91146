#pragma once
// Shared by every driver in bench/: one-line errors and a non-zero exit.
#include <exception>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace safepath::io {

// Runs a driver body; any exception becomes "<program>: error: <what>" on one
// line and exit status 2 (usage errors too: see SAFEPATH_CLI_PARSE).
inline int guarded_main(const char* program, const std::function<int()>& body) {
  try {
    return body();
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
