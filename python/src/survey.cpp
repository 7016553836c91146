// The survey (side-scan sonar along any leg, the lawnmower, binned
// observations) and the online survey study: the registered strategies
// through the library's own study, and a strategy written in Python flown
// under the same rule, budget, scoring and seeds, its rows in
// survey_study.csv's schema.
//
// A Python strategy is a SurveyStrategy (PyStrategy) flown by the library's
// own unit of the study (study::survey_unit_rows, over the strategy-object
// form of online::run_online_survey), so the bindings hold no copy of the leg
// loop or of the unit's scoring and rows. python/tests/test_survey.py still
// holds the result to the survey_study driver's CSV byte for byte (a
// registered strategy through this runner, and a Python strategy that returns
// path_aware's own choice).
#include <cmath>
#include <memory>
#include <optional>

#include "common.hpp"
#include "safepath/core/error.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/online/belief.hpp"
#include "safepath/online/candidates.hpp"
#include "safepath/online/strategy.hpp"
#include "safepath/plan/risk.hpp"
#include "safepath/study/analysis/survey_summary.hpp"
#include "safepath/study/run/study_fields.hpp"
#include "safepath/study/run/survey_study.hpp"
#include "safepath/study/report/survey_tables.hpp"
#include "safepath/study/schema/survey_study.hpp"
#include "safepath/survey/lawnmower.hpp"
#include "safepath/survey/online_survey.hpp"

namespace safepath::python {

namespace {

py::array_t<double> legs_to_array(const std::vector<survey::Leg>& legs) {
  py::array_t<double> a({static_cast<py::ssize_t>(legs.size()), py::ssize_t(4)});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < legs.size(); ++i)
    v(i, 0) = legs[i].from.x, v(i, 1) = legs[i].from.y, v(i, 2) = legs[i].to.x, v(i, 3) = legs[i].to.y;
  return a;
}

py::array_t<double> samples_to_array(const std::vector<survey::SonarSample>& samples) {
  py::array_t<double> a({static_cast<py::ssize_t>(samples.size()), py::ssize_t(4)});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < samples.size(); ++i)
    v(i, 0) = samples[i].x, v(i, 1) = samples[i].y, v(i, 2) = samples[i].value, v(i, 3) = samples[i].leg;
  return a;
}

py::tuple observations_tuple(survey::Observations o) {
  return py::make_tuple(std::move(o.X), std::move(o.y), o.count);
}

// A leg from a Leg or any four numbers (from_x, from_y, to_x, to_y); `what`
// names the value in errors.
survey::Leg leg_from_object(const py::handle& object, const std::string& what) {
  if (py::isinstance<survey::Leg>(object)) return object.cast<survey::Leg>();
  std::vector<double> v;
  try {
    v = object.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
  }
  if (v.size() != 4)
    throw core::InputError(what, "value " + py::repr(object).cast<std::string>(),
                           "a Leg, four numbers (from_x, from_y, to_x, to_y) in metres, or None");
  for (double x : v)
    if (!std::isfinite(x)) throw core::InputError(what, "value " + py::repr(object).cast<std::string>(), "finite coordinates");
  return {{v[0], v[1]}, {v[2], v[3]}};
}

// What a strategy written in Python sees when it chooses the next leg: the
// library's SurveyView (the survey, the candidates, the belief and its mean,
// the plan and its posterior), valid only during the call (it points into the
// run).
struct View {
  const online::SurveyView* view = nullptr;
  bool valid = false;
  mutable std::optional<field::Field> sd;
  mutable std::optional<std::vector<double>> bin_variance;

  const online::SurveyView& get() const {
    if (!valid)
      throw std::runtime_error("SurveyView: used after the strategy call returned (it is valid only during the call)");
    return *view;
  }
  // The latent sd on the field's grid, computed on first use (sd and variance share it).
  const field::Field& latent_sd() const {
    const online::SurveyView& s = get();
    if (!sd) {
      py::gil_scoped_release free;
      sd = s.belief.sd(s.survey.extent());
    }
    return *sd;
  }
};

// A strategy written in Python: a callable strategy(view) -> next leg or None.
class PyStrategy final : public online::SurveyStrategy {
 public:
  explicit PyStrategy(py::object callable) : callable_(std::move(callable)) {}
  ~PyStrategy() override {
    py::gil_scoped_acquire hold;
    callable_ = py::object();
  }
  // Called with the GIL released (the run releases it); taken back here.
  std::optional<survey::Leg> next_leg(const online::SurveyView& view) override {
    py::gil_scoped_acquire hold;
    auto v = std::make_shared<View>();
    v->view = &view, v->valid = true;
    py::object result;
    try {
      result = callable_(v);
    } catch (...) {
      v->valid = false;
      throw;
    }
    v->valid = false;
    if (result.is_none()) return std::nullopt;
    return leg_from_object(result, "the strategy's next leg");
  }

 private:
  py::object callable_;
};

// A strategy by registry name, for Python to call on a view (Strategy).
struct NamedStrategy {
  std::string name;
  std::unique_ptr<online::SurveyStrategy> strategy;

  // Its choice in `view`, or None; the GIL is released while it chooses.
  py::object next_leg(const View& v) {
    const online::SurveyView& view = v.get();
    std::optional<survey::Leg> leg;
    {
      py::gil_scoped_release free;
      leg = strategy->next_leg(view);
    }
    return leg ? py::cast(*leg) : py::none();
  }
};

// The study's settings checked under the Python arguments' names.
void check_settings(const study::SurveyStudyConfig& c) {
  online::check_rule(c.rule, "epsilon", "delta", "sensed");
  plan::check_kappas(c.kappas, "kappas");
  if (!(c.budget_fraction > 0 && c.budget_fraction <= 1))
    throw core::InputError("budget_fraction", io::format_number(c.budget_fraction),
                           "a share of the full lawnmower's distance in (0, 1]");
  if (c.draws < 2) throw core::InputError("draws", std::to_string(c.draws), "a whole number >= 2");
  survey::validated(c.survey);
}

study::SurveyStudyConfig settings_from(double bin_size, int draws, double budget_fraction, double epsilon,
                                       double delta, double sensed, const std::vector<double>& kappas,
                                       const std::string& fields) {
  study::SurveyStudyConfig c;
  c.survey.bin_size_m = bin_size;
  c.draws = draws;
  c.budget_fraction = budget_fraction;
  c.rule = {epsilon, delta, sensed};
  c.kappas = kappas;
  if (fields != "realisations" && fields != "fixed")
    throw core::InputError("fields", "'" + fields + "'", "one of realisations, fixed");
  c.fields = scenario::field_mode_named(fields);
  check_settings(c);
  return c;
}

}  // namespace

void init_survey(py::module_& m) {
  py::class_<survey::SurveyConfig>(m, "SurveyConfig",
                                   "The survey's sonar and binning settings (docs/design.md §4.2, the paper's).")
      .def(py::init([](double lane_spacing_m, double first_leg_offset_m, double min_range_m, double max_range_m,
                       double ping_spacing_m, double sample_spacing_m, double noise_fraction, double bin_size_m,
                       std::uint64_t seed) {
             survey::SurveyConfig c{lane_spacing_m, first_leg_offset_m, min_range_m, max_range_m, ping_spacing_m,
                                    sample_spacing_m, noise_fraction, bin_size_m, seed};
             return survey::validated(c);
           }),
           py::kw_only(), py::arg("lane_spacing_m") = 5.0, py::arg("first_leg_offset_m") = 2.5,
           py::arg("min_range_m") = 10.0, py::arg("max_range_m") = 20.0, py::arg("ping_spacing_m") = 1.0,
           py::arg("sample_spacing_m") = 1.0, py::arg("noise_fraction") = 1e-4, py::arg("bin_size_m") = 5.0,
           py::arg("seed") = 1)
      .def_readwrite("lane_spacing_m", &survey::SurveyConfig::lane_spacing_m)
      .def_readwrite("first_leg_offset_m", &survey::SurveyConfig::first_leg_offset_m)
      .def_readwrite("min_range_m", &survey::SurveyConfig::min_range_m, "sonar occlusion under the vehicle")
      .def_readwrite("max_range_m", &survey::SurveyConfig::max_range_m)
      .def_readwrite("ping_spacing_m", &survey::SurveyConfig::ping_spacing_m)
      .def_readwrite("sample_spacing_m", &survey::SurveyConfig::sample_spacing_m)
      .def_readwrite("noise_fraction", &survey::SurveyConfig::noise_fraction, "uniform noise, share of max(truth)")
      .def_readwrite("bin_size_m", &survey::SurveyConfig::bin_size_m, "square bins the GP sees; 0 = every sample")
      .def_readwrite("seed", &survey::SurveyConfig::seed, "sensor noise");

  py::class_<survey::Leg>(m, "Leg",
                          "A straight survey leg flown from (from_x, from_y) to (to_x, to_y), metres. Wherever a leg\n"
                          "is expected, four numbers in that order do too.")
      .def(py::init([](double fx, double fy, double tx, double ty) { return survey::Leg{{fx, fy}, {tx, ty}}; }),
           py::arg("from_x"), py::arg("from_y"), py::arg("to_x"), py::arg("to_y"))
      .def_property_readonly("from_x", [](const survey::Leg& l) { return l.from.x; })
      .def_property_readonly("from_y", [](const survey::Leg& l) { return l.from.y; })
      .def_property_readonly("to_x", [](const survey::Leg& l) { return l.to.x; })
      .def_property_readonly("to_y", [](const survey::Leg& l) { return l.to.y; })
      .def_property_readonly("length", &survey::Leg::length)
      .def("__iter__", [](const survey::Leg& l) { return py::iter(py::make_tuple(l.from.x, l.from.y, l.to.x, l.to.y)); })
      .def("__eq__", [](const survey::Leg& a, const survey::Leg& b) {
        return a.from.x == b.from.x && a.from.y == b.from.y && a.to.x == b.to.x && a.to.y == b.to.y;
      })
      .def("__repr__", [](const survey::Leg& l) {
        return "Leg(" + io::format_number(l.from.x) + ", " + io::format_number(l.from.y) + ", " +
               io::format_number(l.to.x) + ", " + io::format_number(l.to.y) + ")";
      });

  py::class_<survey::SonarRecord>(m, "SonarRecord",
                                  "The side-scan sonar along any straight leg (docs/design.md §4.2): pings every\n"
                                  "ping_spacing_m, samples min_range_m..max_range_m to both sides, uniform noise\n"
                                  "seeded by (seed, leg index); what both the lawnmower and the online survey sense.")
      .def(py::init<const field::Field&, const survey::SurveyConfig&>(), py::arg("truth"),
           py::arg("config") = survey::SurveyConfig{})
      .def(
          "sense", [](survey::SonarRecord& r, const py::object& leg, int leg_index) {
            r.sense(leg_from_object(leg, "leg"), leg_index);
          },
          py::arg("leg"), py::arg("leg_index"), "Senses `leg` as leg number `leg_index` (its noise stream).")
      .def_property_readonly("samples", [](const survey::SonarRecord& r) { return samples_to_array(r.samples()); },
                             "(n, 4): x, y, value, leg")
      .def("observations", [](const survey::SonarRecord& r) { return observations_tuple(r.observations()); },
           "The binned observations (X (n, 2) bin centres, y (n) bin means, count per bin), in survey order.")
      .def_property_readonly("coverage", &survey::SonarRecord::coverage, py::return_value_policy::reference_internal,
                             "a Field, 1 where a cell has received a sonar sample");

  py::class_<survey::LawnmowerSurvey>(m, "Lawnmower",
                                      "The paper's lawnmower survey: north-south legs lane_spacing_m apart, each\n"
                                      "sensed by the side-scan sonar; turn t is the end of leg t.")
      .def(py::init<const field::Field&, const survey::SurveyConfig&>(), py::arg("truth"),
           py::arg("config") = survey::SurveyConfig{})
      .def_property_readonly("num_legs", &survey::LawnmowerSurvey::num_legs)
      .def_property_readonly("turns_done", &survey::LawnmowerSurvey::turns_done)
      .def_property_readonly("finished", &survey::LawnmowerSurvey::finished)
      .def("advance", &survey::LawnmowerSurvey::advance, "Runs the next leg; False once all are done.")
      .def("advance_to", &survey::LawnmowerSurvey::advance_to, py::arg("turn"),
           py::call_guard<py::gil_scoped_release>())
      .def("leg", &survey::LawnmowerSurvey::leg, py::arg("k"))
      .def_property_readonly("samples", [](const survey::LawnmowerSurvey& l) { return samples_to_array(l.samples()); },
                             "(n, 4): x, y, value, leg")
      .def("observations", [](const survey::LawnmowerSurvey& l) { return observations_tuple(l.observations()); },
           "The binned observations so far: (X (n, 2), y (n), count per bin).")
      .def_property_readonly("coverage", &survey::LawnmowerSurvey::coverage, py::return_value_policy::reference_internal);
  m.def(
      "candidate_legs", [](const field::Field& extent) { return legs_to_array(online::candidate_legs(extent)); },
      py::arg("extent"),
      "The legs the greedy strategies choose from: centres on a 16 m lattice, 16 headings, 40, 80 or 160 m\n"
      "long, every one wholly inside the field; (k, 4) from_x, from_y, to_x, to_y.");
  m.def(
      "full_lawnmower_distance",
      [](const field::Field& extent, const py::object& launch, double bin_size) {
        survey::SurveyConfig c;
        c.bin_size_m = bin_size;
        const field::Pose p = pose_from_object(launch, "launch", 0);
        return study::full_lawnmower_distance(extent, c, p.position());
      },
      py::arg("extent"), py::arg("launch"), py::arg("bin_size") = 5.0,
      "The full lawnmower's survey distance (legs and transits, from the launch): what distances are shares of.");

  py::class_<View, std::shared_ptr<View>>(
      m, "SurveyView",
      "What a survey strategy may look at when it chooses the next leg: the belief (the GP fitted to\n"
      "everything sensed), the current plan with its posterior, and the survey flown so far; never the truth.\n"
      "Valid only during the strategy call.")
      .def_property_readonly(
          "mean", [](const View& v) { return *v.get().mean; },
          "the belief's mean on the field's grid (a Field, unclamped; zeros before any data): what A* planned on")
      .def_property_readonly(
          "sd",
          [](const View& v) { return v.latent_sd(); },
          "the latent posterior sd on the field's grid (a Field; the prior's before any data), computed on first use")
      .def_property_readonly(
          "variance",
          [](const View& v) {
            field::Field var = v.latent_sd();
            for (double& x : var.values()) x *= x;
            return var;
          },
          "the latent posterior variance on the field's grid (sd squared, a Field)")
      .def_property_readonly(
          "plan", [](const View& v) -> py::object {
            const online::SurveyView& s = v.get();
            return s.path ? py::object(path_to_array(*s.path)) : py::none();
          },
          "the current plan (n, 2), A* on the mean (before any data: on an empty field), or None")
      .def_property_readonly(
          "posterior",
          [](const View& v) -> py::object {
            const online::SurveyView& s = v.get();
            if (!s.plan) return py::none();
            const online::PathPosterior& p = *s.plan;
            return py::dict(py::arg("points") = p.points.xy, py::arg("weights") = p.points.weight,
                            py::arg("corridor") = p.corridor, py::arg("mean") = p.mean, py::arg("sd") = p.sd,
                            py::arg("crossing_probability") = p.crossing_probability,
                            py::arg("path_crossing_probability") = p.path_crossing_probability,
                            py::arg("cost_mean") = p.cost_mean, py::arg("cost_sd") = p.cost_sd,
                            py::arg("relative_spread") = p.relative_spread());
          },
          "the plan's posterior (a dict: points, weights, corridor, mean and sd at points then corridor,\n"
          "crossing_probability, path_crossing_probability, cost_mean, cost_sd, relative_spread), or None")
      .def_property_readonly("track", [](const View& v) { return legs_to_array(v.get().survey.legs()); },
                             "the legs flown so far, (k, 4) from_x, from_y, to_x, to_y")
      .def_property_readonly("position", [](const View& v) {
        const field::Point& p = v.get().survey.position();
        return py::make_tuple(p.x, p.y);
      })
      .def_property_readonly("distance_m", [](const View& v) { return v.get().survey.distance_m(); },
                             "flown so far, transits included")
      .def_property_readonly("ready", [](const View& v) { return v.get().belief.ready(); },
                             "the belief holds data (False before the first leg)")
      .def("observations", [](const View& v) { return observations_tuple(v.get().survey.observations()); },
           "the binned observations so far: (X, y, count)")
      .def_property_readonly("candidates", [](const View& v) { return legs_to_array(v.get().candidates.legs); },
                             "the candidate legs, (k, 4)")
      .def_property_readonly("bin_centres", [](const View& v) { return v.get().candidates.map.centres(); },
                             "the survey bins' centres (b, 2), row-major from the south")
      .def_property_readonly(
          "bin_variance",
          [](const View& v) {
            const online::SurveyView& s = v.get();
            if (!v.bin_variance) {
              py::gil_scoped_release free;
              v.bin_variance = online::bin_variance(s);
            }
            return py::array_t<double>(static_cast<py::ssize_t>(v.bin_variance->size()), v.bin_variance->data());
          },
          "each bin's latent variance under the belief (b), what `variance` sums over a swath")
      .def(
          "swath_bins",
          [](const View& v, int candidate) {
            const online::CandidateSet& c = v.get().candidates;
            if (candidate < 0 || candidate >= static_cast<int>(c.swaths.size()))
              throw core::InputError("candidate", std::to_string(candidate),
                                     "an index into candidates, 0.." + std::to_string(c.swaths.size() - 1));
            return c.swaths[static_cast<std::size_t>(candidate)];
          },
          py::arg("candidate"), "the bins candidate leg `candidate`'s sonar swath reaches")
      .def(
          "best_gain_per_metre",
          [](const View& v, const std::vector<double>& values) -> py::object {
            const online::SurveyView& s = v.get();
            if (values.size() != s.candidates.map.values().size())
              throw core::InputError("values", "length " + std::to_string(values.size()),
                                     std::to_string(s.candidates.map.values().size()) + " values, one per bin");
            const auto leg = s.candidates.best_gain_per_metre(values, s.survey.position());
            return leg ? py::cast(*leg) : py::none();
          },
          py::arg("values"),
          "The candidate whose swath holds the most of `values` (one per bin) per metre flown, transit included,\n"
          "or None if none gains anything: how variance and path_aware choose.")
      .def_property_readonly("rule", [](const View& v) {
        const online::StoppingRule& r = v.get().rule;
        return py::dict(py::arg("epsilon") = r.epsilon, py::arg("delta") = r.delta, py::arg("sensed") = r.sensed);
      })
      .def_property_readonly("alpha", [](const View& v) { return v.get().planning.alpha; });

  py::class_<NamedStrategy>(m, "Strategy",
                            "A registered survey strategy (strategy_names()), to call from a strategy written in\n"
                            "Python: Strategy('path_aware').next_leg(view) is path_aware's choice in that view.\n"
                            "Strategies may keep state (the lawnmower counts its legs): one object per run.")
      .def(py::init([](const std::string& name) { return NamedStrategy{name, online::make_strategy(name, "name")}; }),
           py::arg("name"))
      .def_readonly("name", &NamedStrategy::name)
      .def_property_readonly("stops", [](const NamedStrategy& s) { return online::strategy_info(s.name, "name").stops; })
      .def("next_leg", &NamedStrategy::next_leg, py::arg("view"), "The strategy's next leg in `view`, or None.")
      .def("__call__", &NamedStrategy::next_leg, py::arg("view"));
  m.def("strategy_names", &online::strategy_names, "The registered survey strategies (strategies.def).");
  m.def(
      "strategy_info",
      [](const std::string& name) {
        const online::StrategyInfo& i = online::strategy_info(name, "name");
        return py::dict(py::arg("name") = i.name, py::arg("description") = i.description, py::arg("stops") = i.stops);
      },
      py::arg("name"));

  m.def(
      "_survey_unit",
      [](const py::object& scenario, std::uint64_t seed, const std::string& kernel_spec, const py::object& strategy,
         const std::string& name, double bin_size, int draws, double budget_fraction, double epsilon, double delta,
         double sensed, const std::vector<double>& kappas, const std::string& fields, const std::string& scenario_dir) {
        const study::SurveyStudyConfig cfg =
            settings_from(bin_size, draws, budget_fraction, epsilon, delta, sensed, kappas, fields);
        const std::string kernel = gp::kernel_info(kernel_spec, "kernel").name;
        std::unique_ptr<PyStrategy> from_python;  // null: the strategy named
        std::string label = name;
        if (py::isinstance<py::str>(strategy)) {
          label = strategy.cast<std::string>();
          if (label != study::schema::survey_study::kStraight) online::strategy_info(label, "strategy");
        } else {
          if (!PyCallable_Check(strategy.ptr()))
            throw core::InputError("strategy", "type " + py::str(py::type::of(strategy)).cast<std::string>(),
                                   "a registered strategy's name or a callable strategy(view) -> leg or None");
          if (name.empty() || name.find_first_of(",\n\"") != std::string::npos)
            throw core::InputError("name", "'" + name + "'", "a strategy name without commas or quotes for the CSV rows");
          from_python = std::make_unique<PyStrategy>(strategy);
        }
        scenario::Scenario s;
        if (py::isinstance<scenario::Scenario>(scenario)) {
          s = scenario.cast<scenario::Scenario>();
        } else {
          const std::string spec = scenario.cast<std::string>();
          py::gil_scoped_release free;
          s = study::load_study_fields({spec}, {seed}, scenario_dir, [](std::size_t) { return true; }, cfg.fields,
                                       true)[0][0];
        }
        study::SurveyUnitRows rows;
        {
          py::gil_scoped_release free;
          rows = study::survey_unit_rows(s, seed, kernel, label, from_python.get(), cfg);
        }
        return py::dict(py::arg("survey_study") = rows.study, py::arg("survey_tracks") = rows.tracks,
                        py::arg("survey_plans") = rows.plans, py::arg("survey_risk") = rows.risk,
                        py::arg("survey_study_timing") = rows.timing);
      },
      py::arg("scenario"), py::arg("seed"), py::arg("kernel"), py::arg("strategy"), py::arg("name"),
      py::arg("bin_size"), py::arg("draws"), py::arg("budget_fraction"), py::arg("epsilon"), py::arg("delta"),
      py::arg("sensed"), py::arg("kappas"), py::arg("fields"), py::arg("scenario_dir"),
      "One unit of the survey study (safepath.run_strategy wraps it): the CSV lines of its five files.");
  m.def(
      "_run_survey_study",
      [](const std::vector<std::string>& scenarios, const std::vector<std::string>& strategies,
         const std::vector<std::string>& kernels, const std::vector<std::uint64_t>& seeds, double bin_size, int draws,
         double budget_fraction, double epsilon, double delta, double sensed, const std::vector<double>& kappas,
         const std::string& fields, const std::string& scenario_dir, const std::string& out_dir, int jobs,
         int gp_threads) {
        study::SurveyStudyConfig c =
            settings_from(bin_size, draws, budget_fraction, epsilon, delta, sensed, kappas, fields);
        c.scenarios = scenarios, c.strategies = strategies, c.kernels = kernels, c.seeds = seeds;
        c.scenario_dir = scenario_dir, c.out_dir = out_dir, c.jobs = jobs, c.gp_threads = gp_threads;
        py::gil_scoped_release free;
        return study::run_survey_study(c);
      },
      py::arg("scenarios"), py::arg("strategies"), py::arg("kernels"), py::arg("seeds"), py::arg("bin_size"),
      py::arg("draws"), py::arg("budget_fraction"), py::arg("epsilon"), py::arg("delta"), py::arg("sensed"),
      py::arg("kappas"), py::arg("fields"), py::arg("scenario_dir"), py::arg("out_dir"), py::arg("jobs"),
      py::arg("gp_threads"), "The library's survey study into out_dir (safepath.survey_study wraps it).");
  m.def(
      "_write_survey_tables",
      [](const std::string& out_dir, const std::string& tables_dir, double epsilon, double delta, double sensed) {
        const study::SurveySummaryOptions o{{epsilon, delta, sensed}};
        py::gil_scoped_release free;
        study::write_survey_tables(out_dir, tables_dir, o);
      },
      py::arg("out_dir"), py::arg("tables_dir"), py::arg("epsilon"), py::arg("delta"), py::arg("sensed"));
  m.def(
      "_survey_headers",
      [] {
        namespace schema = study::schema;
        return py::dict(py::arg("survey_study") = schema::survey_study::schema().header(),
                        py::arg("survey_tracks") = schema::survey_tracks::schema().header(),
                        py::arg("survey_plans") = schema::survey_plans::schema().header(),
                        py::arg("survey_risk") = schema::survey_risk::schema().header(),
                        py::arg("survey_study_timing") = schema::survey_study_timing::schema().header());
      },
      "The header lines of the survey study's five CSVs (study/schema/survey_study.hpp).");
  m.def("format_number", &io::format_number, py::arg("value"),
        "A number as the suite's CSVs write it (the shorter of %.15g / %.17g that reads back exactly; nan, inf).");
}

}  // namespace safepath::python
