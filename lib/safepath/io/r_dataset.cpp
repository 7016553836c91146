#include "safepath/io/r_dataset.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "safepath/core/error.hpp"

namespace safepath::io {
namespace {

// The names go into a shell command line, so only R's plain names pass.
bool plain_r_name(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_') return false;
  return true;
}

}  // namespace

bool program_on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  return false;
}

std::optional<RMatrix> read_r_dataset(const std::string& r_package, const std::string& dataset,
                                      const std::string& where, const std::string& rscript) {
  if (!plain_r_name(r_package)) throw core::InputError(where, "source.r_package", "a plain R package name, found '" + r_package + "'");
  if (!plain_r_name(dataset)) throw core::InputError(where, "source.dataset", "a plain R data set name, found '" + dataset + "'");
  for (char c : rscript)
    if (!std::isalnum(static_cast<unsigned char>(c)) && std::string("._-/+").find(c) == std::string::npos)
      throw core::InputError(where, "Rscript", "a program name or path without shell characters, found '" + rscript + "'");
  if (!program_on_path(rscript)) return std::nullopt;
  // Dimensions first, then every value in R's column-major order, one a line,
  // with 17 significant digits so a double survives the text.
  const std::string expr = "x <- get('" + dataset + "', envir = asNamespace('" + r_package +
                           "')); if (!is.numeric(x) || length(dim(x)) != 2) stop('not a numeric matrix'); "
                           "cat(dim(x), sprintf('%.17g', x), sep = '\\n')";
  const std::string command = rscript + " --vanilla -e \"" + expr + "\" 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw core::InputError(where, "Rscript", "a program that can be started");
  std::string text;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  const int status = ::pclose(pipe);
  const std::string what = "R data set " + r_package + "::" + dataset;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    // R's own message: from "Error" to "Execution halted", on one line.
    std::size_t from = text.find("Error");
    std::string message = text.substr(from == std::string::npos ? 0 : from);
    message = message.substr(0, message.find("Execution halted"));
    std::string last;
    for (char c : message)
      if (!std::isspace(static_cast<unsigned char>(c))) last += c;
      else if (!last.empty() && last.back() != ' ') last += ' ';
    while (!last.empty() && last.back() == ' ') last.pop_back();
    throw core::InputError(where, what, "a numeric matrix R can load (Rscript failed: " + last + ")");
  }
  std::istringstream in(text);
  RMatrix m;
  if (!(in >> m.rows >> m.cols) || m.rows < 1 || m.cols < 1)
    throw core::InputError(where, what, "a matrix's dimensions first in Rscript's output");
  m.values.reserve(static_cast<std::size_t>(m.rows) * m.cols);
  for (std::string token; in >> token;) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || !std::isfinite(v))
      throw core::InputError(where, what + " value " + std::to_string(m.values.size() + 1), "a finite number, found '" + token + "'");
    m.values.push_back(v);
  }
  if (m.values.size() != static_cast<std::size_t>(m.rows) * m.cols)
    throw core::InputError(where, what, std::to_string(m.rows * m.cols) + " values for a " + std::to_string(m.rows) + " × " +
                                      std::to_string(m.cols) + " matrix, found " + std::to_string(m.values.size()));
  return m;
}

}  // namespace safepath::io
