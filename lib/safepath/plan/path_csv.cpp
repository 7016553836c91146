#include "safepath/plan/path_csv.hpp"

#include <cmath>

#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"

namespace safepath::plan {

void write_path_csv(const std::string& file, const Path& path) {
  io::CsvWriter csv(file, {"x_m", "y_m"});
  for (const field::Point& p : path) csv.row(p.x, p.y);
  csv.commit();
}

Path read_path_csv(const std::string& file, std::size_t min_points) {
  return parse_path_csv(core::read_file(file), file, min_points);
}

Path parse_path_csv(const std::string& text, const std::string& file, std::size_t min_points) {
  const io::NumericTable t = io::parse_numeric_csv(text, file, io::Header::Present);
  const std::size_t cx = t.column_index("x_m"), cy = t.column_index("y_m");
  Path path;
  path.reserve(t.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double x = t.rows[i][cx], y = t.rows[i][cy];
    if (!std::isfinite(x) || !std::isfinite(y))
      throw core::InputError(file, "row " + std::to_string(i + 2), "finite x_m and y_m");
    path.push_back({x, y});
  }
  if (path.size() < min_points)
    throw core::InputError(file, std::to_string(path.size()) + " waypoints",
                         "at least " + std::to_string(min_points) + " waypoints");
  return path;
}

}  // namespace safepath::plan
