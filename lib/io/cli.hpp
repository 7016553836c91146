#pragma once
// Shared by every driver in bench/: one-line errors and a non-zero exit.
#include <exception>
#include <functional>
#include <iostream>
#include <string>

namespace safepath::io {

// Runs a driver body; any exception becomes "<program>: error: <what>" on one
// line and exit status 2 (CLI11's own usage errors keep their codes).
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

}  // namespace safepath::io
