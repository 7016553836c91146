#include "safepath/gp/fit/refit_memo.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include "safepath/gp/linalg/lapack.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/hash.hpp"

namespace safepath::gp {
namespace {

// Two FNV-1a streams from different bases, each mixed by SplitMix64 at the
// end: a collision between two of a study's few thousand fits is out of the
// question.
struct KeyHash {
  std::uint64_t a = 0xcbf29ce484222325ull, b = 0x84222325cbf29ce4ull;
  void add(const void* data, std::size_t bytes) {
    a = core::fnv1a64(data, bytes, a);
    b = core::fnv1a64(data, bytes, b ^ 0x9E3779B97F4A7C15ull);
  }
  void add(const std::string& s) {
    const std::size_t size = s.size();
    add(&size, sizeof size);
    add(s.data(), s.size());
  }
  template <typename Matrix>
  void add_matrix(const Matrix& m) {
    const Eigen::Index shape[2] = {m.rows(), m.cols()};
    add(shape, sizeof shape);
    add(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double));
  }
};

std::string hex_vector(const Eigen::VectorXd& v) {
  std::string s;
  char buf[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%a", i ? " " : "", v[i]);
    s += buf;
  }
  return s;
}

Eigen::VectorXd vector_from(const std::string& text, const std::string& where, const std::string& field) {
  std::istringstream in(text);
  std::vector<double> v;
  std::string word;
  while (in >> word) {
    char* end = nullptr;
    const double x = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end) throw core::InputError(where, field, "hex floating-point numbers");
    v.push_back(x);
  }
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// The instruction sets the compiler may use beyond the baseline (a
// -march=native build, SAFEPATH_NATIVE, adds FMA and wider vectors).
#if defined(__AVX512F__)
constexpr const char* kVectorBuild = "avx512";
#elif defined(__FMA__)
constexpr const char* kVectorBuild = "fma";
#elif defined(__AVX2__)
constexpr const char* kVectorBuild = "avx2";
#else
constexpr const char* kVectorBuild = "baseline";
#endif

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

static_assert(sizeof(FitOptions) == 3 * sizeof(double) + 2 * sizeof(int), "a new FitOptions field must join refit_key");

std::string refit_key(const Regression& model, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                      const FitOptions& options) {
  KeyHash h;
  h.add(std::string(kFitNumerics));
  h.add(model.inference());
  h.add(model.kernel().expression());
  h.add_matrix(model.hyper());
  const double settings[] = {options.max_factor, static_cast<double>(options.max_iterations),
                             static_cast<double>(options.max_evaluations), options.epsilon, options.delta};
  h.add(settings, sizeof settings);
  // What changes the factorisations' and kernels' last bits beyond the
  // inputs: the GP's and the BLAS's thread counts, the BLAS kernel the CPU
  // got, and whether this build was compiled for the host's vector units.
  const int threads[2] = {gp::threads(), lapack::blas_threads()};
  h.add(threads, sizeof threads);
  h.add(lapack::blas_kernel());
  h.add(std::string(kVectorBuild));
  h.add_matrix(X);
  h.add_matrix(y);
  return core::hex64(core::splitmix64(h.a)) + core::hex64(core::splitmix64(h.b));
}

std::string fit_to_text(const FitResult& f) {
  std::ostringstream out;
  out << "start " << hex_vector(f.start) << "\nhyper " << hex_vector(f.hyper) << "\nlower " << hex_vector(f.lower)
      << "\nupper " << hex_vector(f.upper) << "\nstart_nlml " << hex_vector(Eigen::VectorXd::Constant(1, f.start_nlml))
      << "\nnlml " << hex_vector(Eigen::VectorXd::Constant(1, f.nlml)) << "\nevaluations " << f.evaluations
      << "\nfailed_evaluations " << f.failed_evaluations << "\nstop " << one_line(f.stop) << "\n";
  return out.str();
}

FitResult fit_from_text(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  FitResult f;
  std::set<std::string> seen;
  const auto scalar = [&](const std::string& value, const std::string& field) {
    const Eigen::VectorXd v = vector_from(value, where, field);
    if (v.size() != 1) throw core::InputError(where, field, "one number");
    return v[0];
  };
  const auto count = [&](const std::string& value, const std::string& field) {
    char* end = nullptr;
    const long c = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end || c < 0 || c > 1000000000L) throw core::InputError(where, field, "a whole number >= 0");
    return static_cast<int>(c);
  };
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    const std::string field = line.substr(0, space), value = space == std::string::npos ? "" : line.substr(space + 1);
    if (!seen.insert(field).second) throw core::InputError(where, field, "one line of it, found two");
    if (field == "start") f.start = vector_from(value, where, field);
    else if (field == "hyper") f.hyper = vector_from(value, where, field);
    else if (field == "lower") f.lower = vector_from(value, where, field);
    else if (field == "upper") f.upper = vector_from(value, where, field);
    else if (field == "start_nlml") f.start_nlml = scalar(value, field);
    else if (field == "nlml") f.nlml = scalar(value, field);
    else if (field == "evaluations") f.evaluations = count(value, field);
    else if (field == "failed_evaluations") f.failed_evaluations = count(value, field);
    else if (field == "stop") f.stop = value;
    else
      throw core::InputError(where, field.empty() ? "line" : field,
                           "one of start, hyper, lower, upper, start_nlml, nlml, evaluations, failed_evaluations, stop");
  }
  if (seen.size() != 9) throw core::InputError(where, "fit", "the 9 fields of a remembered fit");
  const Eigen::Index h = f.start.size();
  if (h == 0 || f.hyper.size() != h || f.lower.size() != h || f.upper.size() != h)
    throw core::InputError(where, "hyper", "start, hyper, lower and upper of one length");
  return f;
}

RefitMemo::RefitMemo(const std::string& dir) : store_(dir, kFitNumerics, /*keep_records=*/false) {}

std::optional<FitResult> RefitMemo::find(const std::string& key) const {
  if (!store_.done(key)) return std::nullopt;
  return fit_from_text(store_.load(key), store_.path(key));
}

bool RefitMemo::remember(const std::string& key, const FitResult& fit) const {
  try {
    store_.save(key, fit_to_text(fit));
    return true;
  } catch (const std::exception& e) {
    // A memo that cannot be written costs only what it would have saved.
    if (!warned_.exchange(true))
      std::cerr << "refit memo: " << e.what() << " (fits are not remembered in " << store_.dir() << ")\n";
    return false;
  }
}

}  // namespace safepath::gp
