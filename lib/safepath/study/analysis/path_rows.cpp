#include "safepath/study/analysis/path_rows.hpp"

#include <stdexcept>

#include "safepath/core/error.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/study/schema/paths.hpp"

namespace safepath::study {

std::vector<PathRow> read_path_rows(const std::string& paths_csv) {
  namespace col = schema::paths;
  const io::SchemaTable t = io::read_schema_csv(paths_csv, col::schema());
  std::vector<PathRow> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto text = [&](col::Column c) -> const std::string& { return t.text(i, c); };
    PathRow row;
    row.scenario = text(col::scenario), row.planner = text(col::planner), row.phase = text(col::phase);
    row.status = text(col::status);
    const std::string line = "line " + std::to_string(t.line(i));
    try {
      row.alpha = std::stod(text(col::alpha));
    } catch (const std::exception&) {
      throw core::InputError(paths_csv, line + " alpha", "a number");
    }
    const std::string& seed = text(col::seed);
    try {
      std::size_t used = 0;
      row.seed = std::stoull(seed, &used);
      if (used != seed.size() || seed.front() == '-') throw std::invalid_argument("seed");
    } catch (const std::exception&) {
      throw core::InputError(paths_csv, line + " seed", "a non-negative integer");
    }
    try {
      double* metrics[6] = {&row.length_m, &row.complexity_gp, &row.complexity_truth, &row.cost, &row.mean_c, &row.max_c};
      const col::Column cols[6] = {col::length_m, col::complexity_gp, col::complexity_truth,
                                   col::cost,     col::mean_c,        col::max_c};
      for (int k = 0; k < 6; ++k) *metrics[k] = std::stod(text(cols[k]));
    } catch (const std::exception&) {
      throw core::InputError(paths_csv, line, "numbers (or nan) in the metric columns");
    }
    out.push_back(row);
  }
  return out;
}

}  // namespace safepath::study
