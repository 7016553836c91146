#include "safepath/io/r_dataset.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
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

bool plain_path(const std::string& s, const std::string& extra) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && extra.find(c) == std::string::npos) return false;
  return true;
}

void check_name(const std::string& name, const std::string& where, const std::string& field, const std::string& what) {
  if (!plain_r_name(name)) throw core::InputError(where, field, "a plain R " + what + " name, found '" + name + "'");
}

// R's own message: from "Error" to "Execution halted", on one line.
std::string r_error(const std::string& text) {
  const std::size_t from = text.find("Error");
  std::string message = text.substr(from == std::string::npos ? 0 : from);
  message = message.substr(0, message.find("Execution halted"));
  std::string line;
  for (char c : message)
    if (!std::isspace(static_cast<unsigned char>(c))) line += c;
    else if (!line.empty() && line.back() != ' ') line += ' ';
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

// The R program: load, check it is a numeric matrix, clip the window, print
// the dimensions, the window's place and every value in column-major order,
// one a line, with 17 significant digits so a double survives the text.
std::string r_program(const RMatrixQuery& q) {
  std::string load;
  if (!q.raster_file.empty()) {
    load = "x <- terra::as.matrix(terra::rast('" + q.raster_file + "')[[1]], wide = TRUE); ";
  } else {
    const std::string file = q.data_file.empty() ? q.dataset : q.data_file;
    load = "e <- new.env(); suppressWarnings(utils::data(list = '" + file + "', package = '" + q.r_package +
           "', envir = e)); if (!exists('" + q.dataset + "', envir = e, inherits = FALSE)) stop('data set not found'); "
           "x <- get('" + q.dataset + "', envir = e)";
    for (const std::string& m : q.member) load += "[['" + m + "']]";
    load += "; ";
  }
  if (q.transpose) load += "x <- t(x); ";
  const auto n = [](int v) { return std::to_string(v); };
  return "if (!requireNamespace('" + q.r_package + "', quietly = TRUE)) { cat('absent'); quit(status = 0) }; " + load +
         "if (!is.numeric(x) || length(dim(x)) != 2) stop('not a numeric matrix'); "
         "r0 <- max(1, " + n(q.row + 1) + "); r1 <- min(nrow(x), " + n(q.row + q.rows) + "); "
         "c0 <- max(1, " + n(q.col + 1) + "); c1 <- min(ncol(x), " + n(q.col + q.cols) + "); "
         "if (r0 > r1 || c0 > c1) stop(paste('the window lies outside the', nrow(x), 'x', ncol(x), 'matrix')); "
         "w <- x[r0:r1, c0:c1, drop = FALSE]; "
         "cat(dim(x), r0 - 1, c0 - 1, dim(w), sprintf('%.17g', w), sep = '\\n')";
}

}  // namespace

std::string RMatrixQuery::label() const {
  if (!raster_file.empty()) return raster_file + " (read by terra)";
  std::string s = "R data set " + r_package + "::" + dataset;
  for (const std::string& m : member) s += "$" + m;
  return s;
}

bool program_on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  return false;
}

RRead read_r_matrix(const RMatrixQuery& q, const std::string& where, const std::string& rscript) {
  check_name(q.r_package, where, "source.r_package", "package");
  if (q.raster_file.empty()) {
    check_name(q.dataset, where, "source.dataset", "data set");
    if (!q.data_file.empty()) check_name(q.data_file, where, "source.data_file", "data set");
  } else if (!plain_path(q.raster_file, "/._-+")) {
    throw core::InputError(where, "source.file", "a path of letters, digits and / . _ - +, found '" + q.raster_file + "'");
  }
  for (const std::string& m : q.member) check_name(m, where, "source.member", "list element");
  if (q.rows < 1 || q.cols < 1) throw core::InputError(where, q.label(), "a window of at least one cell");
  if (!plain_path(rscript, "._-/+"))
    throw core::InputError(where, "Rscript", "a program name or path without shell characters, found '" + rscript + "'");
  if (!program_on_path(rscript)) return {std::nullopt, "Rscript"};
  const std::string command = rscript + " --vanilla -e \"" + r_program(q) + "\" 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw core::InputError(where, "Rscript", "a program that can be started");
  std::string text;
  char buffer[65536];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, got);
  const int status = ::pclose(pipe);
  const std::string what = q.label();
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw core::InputError(where, what, "a numeric matrix R can load (Rscript failed: " + r_error(text) + ")");
  if (text == "absent") return {std::nullopt, "R package " + q.r_package};
  std::istringstream in(text);
  RMatrix m;
  if (!(in >> m.full_rows >> m.full_cols >> m.row >> m.col >> m.rows >> m.cols) || m.rows < 1 || m.cols < 1)
    throw core::InputError(where, what, "a matrix's dimensions first in Rscript's output");
  m.values.reserve(static_cast<std::size_t>(m.rows) * m.cols);
  for (std::string token; in >> token;) {
    char* end = nullptr;
    const double v = token == "NA" ? std::numeric_limits<double>::quiet_NaN() : std::strtod(token.c_str(), &end);
    if (token != "NA" && (end == token.c_str() || *end != '\0' || !std::isfinite(v)))
      throw core::InputError(where, what + " value " + std::to_string(m.values.size() + 1), "a finite number or NA, found '" + token + "'");
    m.values.push_back(v);
  }
  if (m.values.size() != static_cast<std::size_t>(m.rows) * m.cols)
    throw core::InputError(where, what, std::to_string(m.rows * m.cols) + " values for a " + std::to_string(m.rows) + " × " +
                                      std::to_string(m.cols) + " window, found " + std::to_string(m.values.size()));
  return {std::move(m), ""};
}

}  // namespace safepath::io
