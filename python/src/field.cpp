// Fields, .asc files, scenarios (the families a-h, their realisations, the
// real fields) and a field's start-goal queries with their difficulty.
#include <optional>

#include "common.hpp"
#include "safepath/core/error.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/field/esri_ascii.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/scenario/scenario.hpp"

namespace safepath::python {

void init_field(py::module_& m) {
  py::class_<field::Pose>(m, "Pose",
                             "A position in metres (field coordinates) and a heading in radians, counter-clockwise "
                             "from east (+x). The scenarios' start and goal, and the planners' endpoints.")
      .def(py::init<>())
      .def(py::init([](double x, double y, double heading) { return field::Pose{x, y, heading}; }), py::arg("x"),
           py::arg("y"), py::arg("heading") = 0.0)
      .def_readwrite("x", &field::Pose::x)
      .def_readwrite("y", &field::Pose::y)
      .def_readwrite("heading", &field::Pose::heading, "radians: 0 = east, counter-clockwise")
      .def("__iter__", [](const field::Pose& p) { return py::iter(py::make_tuple(p.x, p.y, p.heading)); })
      .def("__eq__", [](const field::Pose& a, const field::Pose& b) {
        return a.x == b.x && a.y == b.y && a.heading == b.heading;
      })
      .def("__repr__", [](const field::Pose& p) {
        return "Pose(x=" + py::repr(py::float_(p.x)).cast<std::string>() + ", y=" +
               py::repr(py::float_(p.y)).cast<std::string>() + ", heading=" +
               py::repr(py::float_(p.heading)).cast<std::string>() + ")";
      });

  py::class_<field::Field>(m, "Field",
                           "A scalar field on a regular grid of square cells: seabed complexity, the GP's prediction\n"
                           "of it, or a cost derived from it. Metres, origin at the lower-left corner of the\n"
                           "lower-left cell; row 0 is the southernmost row (an .asc file stores north first).\n\n"
                           "Field(values, cell_size=1.0, x0=0.0, y0=0.0): values is a 2-D array (rows, cols),\n"
                           "row 0 south, copied once into the field. Field.values is a view of the field's own\n"
                           "storage (no copy): writing to it changes the field.")
      .def(py::init([](const py::array_t<double, py::array::c_style | py::array::forcecast>& values, double cell_size,
                       double x0, double y0) { return field_from_array(values, cell_size, x0, y0, "values"); }),
           py::arg("values"), py::arg("cell_size") = 1.0, py::arg("x0") = 0.0, py::arg("y0") = 0.0)
      .def_property_readonly(
          "values", [](py::object self) { return field_view(self.cast<field::Field&>(), self); },
          "The cells as a (rows, cols) float64 view of the field's storage, row 0 south (no copy).")
      .def_property_readonly("cols", &field::Field::cols)
      .def_property_readonly("rows", &field::Field::rows)
      .def_property_readonly("shape", [](const field::Field& f) { return py::make_tuple(f.rows(), f.cols()); })
      .def_property_readonly("cell_size", &field::Field::cell_size)
      .def_property_readonly("x0", &field::Field::x0)
      .def_property_readonly("y0", &field::Field::y0)
      .def_property_readonly("width", &field::Field::width)
      .def_property_readonly("height", &field::Field::height)
      .def_property_readonly("extent", [](const field::Field& f) {
        return py::make_tuple(f.x0(), f.x0() + f.width(), f.y0(), f.y0() + f.height());
      }, "(x0, x1, y0, y1) in metres: matplotlib's imshow(values, origin='lower', extent=...)")
      .def("sample", py::overload_cast<double, double>(&field::Field::sample, py::const_), py::arg("x"), py::arg("y"),
           "Bilinear interpolation between cell centres; beyond the outermost centres the edge value is held.")
      .def("cell_centers", &field::Field::cell_centers,
           "All cell centres in index order (row by row from the south) as an (n, 2) array: GP query points.")
      .def("content_hash", &field::Field::content_hash, "Eight hex digits naming the values (FNV-1a).")
      .def("min", &field::Field::min_value)
      .def("max", &field::Field::max_value)
      .def("copy", [](const field::Field& f) { return field::Field(f); })
      .def("__repr__", [](const field::Field& f) {
        return "Field(" + std::to_string(f.rows()) + " rows x " + std::to_string(f.cols()) + " cols of " +
               py::repr(py::float_(f.cell_size())).cast<std::string>() + " m)";
      });

  m.def(
      "read_asc",
      [](const std::string& path, bool require_unit_range, std::optional<double> nodata_fill) {
        return field::read_asc(path, {require_unit_range, nodata_fill});
      },
      py::arg("path"), py::arg("require_unit_range") = true, py::arg("nodata_fill") = py::none(),
      "Reads an ESRI ASCII grid (.asc) into a Field (its values: field.values, row 0 south).\n"
      "require_unit_range: complexity fields must lie in [0, 1]; False for other quantities.\n"
      "nodata_fill: NODATA cells are an error unless a fill value is given.\n"
      "Raises ValueError naming the file, the header key or row/column, and what was expected.");
  m.def("write_asc", &field::write_asc, py::arg("path"), py::arg("field"),
        "Writes a Field as .asc, byte-deterministic text, atomically (a temporary name, then renamed).");
  m.def("format_asc", &field::format_asc, py::arg("field"), "The .asc text write_asc writes.");
  m.def(
      "parse_asc",
      [](const std::string& text, const std::string& source, bool require_unit_range) {
        return field::parse_asc(text, source, {require_unit_range, std::nullopt});
      },
      py::arg("text"), py::arg("source") = "text", py::arg("require_unit_range") = true,
      "Parses .asc text; errors name `source`.");

  py::class_<scenario::Scenario>(m, "Scenario",
                                 "A ground-truth complexity field and the planning problem on it (start and goal).")
      .def_readonly("id", &scenario::Scenario::id, "'a'..'h' (a family), a real field's name, or a file's stem")
      .def_readonly("realisation", &scenario::Scenario::realisation, "which of a family's realisations truth is")
      .def_readonly("name", &scenario::Scenario::name)
      .def_readonly("grid_path", &scenario::Scenario::grid_path)
      .def_readonly("truth", &scenario::Scenario::truth, "the ground truth, a Field with values in [0, 1]")
      .def_readonly("start", &scenario::Scenario::start)
      .def_readonly("goal", &scenario::Scenario::goal)
      .def_property_readonly("label", [](const scenario::Scenario& s) { return problem::field_name(s); },
                             "how tables name the field: 'a#3', or a fixed field's id")
      .def("__repr__", [](const scenario::Scenario& s) { return "Scenario('" + problem::field_name(s) + "')"; });

  m.def("scenario_dir", &default_scenario_dir,
        "Where scenario ids resolve by default: $SAFEPATH_SCENARIO_DIR, else the installed copy, else the source "
        "tree's scenarios/ (the module built in the tree).");
  m.def(
      "load_scenario",
      [](const std::string& spec, std::optional<std::string> dir) {
        return scenario::load_scenario(spec, dir ? *dir : default_scenario_dir());
      },
      py::arg("spec"), py::arg("scenario_dir") = py::none(),
      "A scenario by id ('a'..'h': realisation 1, the committed grid), by a real field's name ('volcano'), or by a\n"
      "path to a scenario .json or a bare .asc (start and goal 10 m in from opposite corners).");
  m.def(
      "load_study_field",
      [](const std::string& spec, std::uint64_t seed, std::optional<std::string> dir) {
        return scenario::load_study_field(spec, seed, dir ? *dir : default_scenario_dir());
      },
      py::arg("spec"), py::arg("seed"), py::arg("scenario_dir") = py::none(),
      "The field study seed `seed` runs on, as the studies load it: a family's realisation `seed`, any other "
      "scenario as loaded.");
  m.def("realisation_of", &scenario::realisation_of, py::arg("base"), py::arg("realisation"),
        "`base` (a family's realisation 1) with its truth replaced by realisation `realisation`.");
  m.def(
      "generate_realisation",
      [](const std::string& id, std::uint64_t realisation, int cols, int rows, double cell) {
        if (id.size() != 1) throw core::InputError("id", "'" + id + "'", "a family id 'a'..'h'");
        return scenario::generate_realisation(id[0], realisation, cols, rows, cell);
      },
      py::arg("id"), py::arg("realisation"), py::arg("cols") = 256, py::arg("rows") = 256, py::arg("cell") = 1.0,
      "Realisation `realisation` (>= 1) of family `id` as a Field (1 is the committed grid); a pure function of "
      "the family's seed and the number.");
  m.def(
      "families",
      [] {
        py::list out;
        for (const auto& b : scenario::builtin_scenarios())
          out.append(py::dict(py::arg("id") = std::string(1, b.id), py::arg("name") = b.name,
                              py::arg("description") = b.description, py::arg("seed") = b.seed,
                              py::arg("sub_bin_features") = b.sub_bin_features));
        return out;
      },
      "The synthetic scenario families a-h, each a dict: id, name, description, seed, sub_bin_features.");
  m.def("is_family", &scenario::is_family, py::arg("scenario_id"));
  m.def("cluster_of", &scenario::cluster_of, py::arg("scenario_id"),
        "The cluster a field counts in when fields are judged together (a family's id, a raster's prefix).");
  m.def("is_safe_path_problem", &scenario::is_safe_path_problem, py::arg("field"), py::arg("inset") = 10.0);

  // Queries (problem/queries.hpp).
  py::class_<problem::Query>(m, "Query", "A start-goal query of a field; index 0 is the scenario's own.")
      .def_readonly("index", &problem::Query::index)
      .def_readonly("start", &problem::Query::start)
      .def_readonly("goal", &problem::Query::goal);
  py::class_<problem::Difficulty>(m, "Difficulty",
                                  "What the straight start-goal line (no survey, no model) misses on the truth, against\n"
                                  "the oracle (A* on the dilated truth), both in the polyline form of l + alpha*chi.")
      .def_readonly("straight_safety", &problem::Difficulty::straight_safety)
      .def_readonly("straight_cost", &problem::Difficulty::straight_cost)
      .def_readonly("oracle_cost", &problem::Difficulty::oracle_cost)
      .def_readonly("straight_relative_regret", &problem::Difficulty::straight_relative_regret)
      .def_readonly("oracle_detour", &problem::Difficulty::oracle_detour)
      .def_property_readonly("hard", &problem::Difficulty::hard, "the straight line is not good on the truth");
  py::class_<problem::RatedQuery>(m, "RatedQuery")
      .def_readonly("query", &problem::RatedQuery::query)
      .def_readonly("difficulty", &problem::RatedQuery::difficulty)
      .def("__repr__", [](const problem::RatedQuery& q) {
        return "RatedQuery(index=" + std::to_string(q.query.index) + ", hard=" + (q.difficulty.hard() ? "True" : "False") +
               ")";
      });
  m.def(
      "field_queries",
      [](const scenario::Scenario& s, int count, double alpha) {
        problem::QueryRules rules;
        rules.count = count;
        rules.alpha = alpha;
        problem::check_rules(rules, "count");
        return problem::field_queries(s, rules);
      },
      py::arg("scenario"), py::arg("count") = 16, py::arg("alpha") = 0.75,
      py::call_guard<py::gil_scoped_release>(),
      "The field's start-goal queries with their difficulty: its committed queries file when there is one (the\n"
      "file's queries, whatever `count`), else `count` drawn from the field's seed (query 0 the scenario's own,\n"
      "at least half hard where the field allows), the difficulty rated at `alpha`.");
  m.def(
      "rate_query",
      [](const scenario::Scenario& s, const py::object& start, const py::object& goal, double alpha) {
        const double b = bearing(start, goal);
        const problem::Query q{0, pose_from_object(start, "start", b), pose_from_object(goal, "goal", b)};
        py::gil_scoped_release free;
        return problem::rate_query(s, plan::cost_field(s.truth), q, alpha);
      },
      py::arg("scenario"), py::arg("start"), py::arg("goal"), py::arg("alpha") = 0.75,
      "The difficulty of a start-goal pair on the scenario's truth; ValueError if no safe path joins them.");
}

}  // namespace safepath::python
