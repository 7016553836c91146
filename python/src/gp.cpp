// The GP: kernels by name or expression, the exact GP and the Vecchia GP
// behind one class (gp::Regression), the hyperparameter fit with the suite's
// options, NLML and gradient, predictions at points and on a grid.
#include <cmath>
#include <memory>

#include "common.hpp"
#include "safepath/core/error.hpp"
#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/exact/local_gp.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/inference.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"

namespace safepath::python {

namespace {

// A GP model as Python holds it: the library's Regression behind a pointer
// (clone()-able, so a Python copy is a real copy).
struct Gp {
  std::unique_ptr<gp::Regression> model;
};

gp::VecchiaOrdering ordering_named(const std::string& name) {
  for (const auto o : {gp::VecchiaOrdering::MaxMin, gp::VecchiaOrdering::Random})
    if (gp::to_string(o) == name) return o;
  throw core::InputError("ordering", "'" + name + "'", "one of maxmin, random");
}

py::dict prediction_dict(gp::Prediction p) {
  return py::dict(py::arg("mean") = std::move(p.mean), py::arg("var_latent") = std::move(p.var_latent),
                  py::arg("var_noisy") = std::move(p.var_noisy));
}

py::dict fit_result_dict(const gp::FitResult& r) {
  return py::dict(py::arg("start") = r.start, py::arg("hyper") = r.hyper, py::arg("lower") = r.lower,
                  py::arg("upper") = r.upper, py::arg("start_nlml") = r.start_nlml, py::arg("nlml") = r.nlml,
                  py::arg("evaluations") = r.evaluations, py::arg("failed_evaluations") = r.failed_evaluations,
                  py::arg("stop") = r.stop);
}

gp::FitOptions fit_options(double max_factor, int max_iterations, int max_evaluations, double epsilon, double delta) {
  if (!(max_factor >= 0) || !std::isfinite(max_factor))
    throw core::InputError("max_factor", std::to_string(max_factor), "a finite factor >= 0 (0 or <= 1: no box)");
  if (max_iterations < 1) throw core::InputError("max_iterations", std::to_string(max_iterations), "a whole number >= 1");
  if (max_evaluations < 1)
    throw core::InputError("max_evaluations", std::to_string(max_evaluations), "a whole number >= 1");
  if (!(epsilon > 0)) throw core::InputError("epsilon", std::to_string(epsilon), "a tolerance > 0");
  if (!(delta >= 0)) throw core::InputError("delta", std::to_string(delta), "a tolerance >= 0");
  gp::FitOptions o;
  o.max_factor = max_factor, o.max_iterations = max_iterations, o.max_evaluations = max_evaluations;
  o.epsilon = epsilon, o.delta = delta;
  return o;
}

void check_points(const Eigen::MatrixXd& X, const char* name) {
  if (X.cols() != 2) throw core::InputError(name, "shape", "an (n, 2) array of points x, y in metres, found " +
                                                               std::to_string(X.cols()) + " columns");
}

// The library's fit defaults, the keyword defaults of both fits below.
const gp::FitOptions kFit{};

// L-BFGS-B on (X, y) from g's hyperparameters with the GIL released; `adopt`
// then conditions g on the data at the optimum (GP.optimize), else g is left
// as it was (fit_hyperparameters).
py::dict optimise(Gp& g, const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const gp::FitOptions& o, bool adopt) {
  check_points(X, "X");
  gp::FitResult r;
  {
    py::gil_scoped_release free;
    r = gp::fit_hyperparameters(*g.model, X, y, o);
    if (adopt) {
      g.model->set_hyper(r.hyper);
      g.model->fit(X, y);
    }
  }
  return fit_result_dict(r);
}

}  // namespace

void init_gp(py::module_& m) {
  m.def("kernel_names", &gp::kernel_names, "The registered kernels (kernels.def first).");
  m.def("kernel_description", &gp::kernel_description, py::arg("name"));
  m.def(
      "kernel_info",
      [](const std::string& spec) {
        const gp::KernelInfo k = gp::kernel_info(spec, "spec");
        return py::dict(py::arg("name") = k.name, py::arg("expression") = k.expression, py::arg("label") = k.label,
                        py::arg("local_neighbours") = k.local_neighbours, py::arg("description") = k.description);
      },
      py::arg("spec"),
      "What the suite knows of a kernel spec: name (file-safe, as CSVs spell it), expression, label,\n"
      "local_neighbours (the kernel study's local-GP k, 0 = exact), description.");
  m.def("set_threads", &gp::set_threads, py::arg("threads"),
        "Threads the GP uses (0: the machine's; results are bit-identical at equal counts).");
  m.def("threads", &gp::threads);

  py::class_<gp::Kernel>(m, "Kernel",
                         "A covariance function (GPML conventions: log hyperparameters in GPML order). Made by\n"
                         "make_kernel(spec); a GP owns a copy of its own.")
      .def_property_readonly("name", &gp::Kernel::name)
      .def_property_readonly("expression", &gp::Kernel::expression)
      .def_property_readonly("stationary", &gp::Kernel::stationary)
      .def_property_readonly("hyper_names", &gp::Kernel::hyper_names)
      .def_property("hyper", &gp::Kernel::hyper, &gp::Kernel::set_hyper, "log hyperparameters, GPML order")
      .def(
          "K",
          [](const gp::Kernel& k, const Eigen::MatrixXd& X1, std::optional<Eigen::MatrixXd> X2) {
            check_points(X1, "X1");
            if (X2) check_points(*X2, "X2");
            py::gil_scoped_release free;
            return X2 ? k.K(X1, *X2) : k.K(X1);
          },
          py::arg("X1"), py::arg("X2") = py::none(), "The covariance matrix k(X1_i, X2_j) (X2 omitted: X1 with itself).")
      .def(
          "diag", [](const gp::Kernel& k, const Eigen::MatrixXd& X) { check_points(X, "X"); return k.diag(X); },
          py::arg("X"))
      .def("__repr__", [](const gp::Kernel& k) { return "Kernel('" + k.expression() + "')"; });
  m.def(
      "make_kernel", [](const std::string& spec) { return gp::make_kernel(spec, "spec"); }, py::arg("spec"),
      "A kernel at its initial hyperparameters (ell = 10 m, sf = 1) by registered name ('matern3',\n"
      "'matern_add', ...) or expression ('sum(scale(matern3),scale(matern5))', 'prod(scale(se),matern1)', or\n"
      "the file-safe 'sum-scale-matern3-scale-matern5'). ValueError names the offending token.");

  py::class_<Gp>(m, "GP",
                 "GP regression in GPML's conventions: zero mean, Gaussian noise with sd sn, hyperparameters on\n"
                 "the log scale (the kernel's in GPML order, then log sn). inference='exact' is the paper's GP\n"
                 "(Cholesky of all n observations; local_neighbours=k > 0 predicts each point from its k\n"
                 "nearest); inference='vecchia' the Vecchia approximation (each observation conditioned on its\n"
                 "`neighbours` nearest earlier ones in `ordering`: 'maxmin' or 'random' with\n"
                 "`vecchia_seed`), O(n m^3). Long calls release the GIL; one thread at a time per GP.")
      .def(py::init([](const std::string& kernel, double log_sn, const std::string& inference, int neighbours,
                       const std::string& ordering, std::uint64_t vecchia_seed, int local_neighbours) {
             gp::InferenceOptions o;
             if (inference != "exact" && inference != "vecchia")
               throw core::InputError("inference", "'" + inference + "'", "one of exact, vecchia");
             o.method = gp::parse_inference(inference);
             if (neighbours < 1) throw core::InputError("neighbours", std::to_string(neighbours), "a whole number >= 1");
             if (local_neighbours < 0)
               throw core::InputError("local_neighbours", std::to_string(local_neighbours), "a whole number >= 0");
             if (o.method == gp::InferenceMethod::Vecchia && local_neighbours > 0)
               throw core::InputError("local_neighbours", std::to_string(local_neighbours),
                                      "0 with inference='vecchia' (it predicts from its neighbours)");
             if (!std::isfinite(log_sn)) throw core::InputError("log_sn", std::to_string(log_sn), "a finite number");
             o.vecchia.neighbours = neighbours;
             o.vecchia.ordering = ordering_named(ordering);
             o.vecchia.seed = vecchia_seed;
             o.local_neighbours = local_neighbours;
             return Gp{gp::make_regression(gp::make_kernel(kernel, "kernel"), log_sn, o)};
           }),
           py::arg("kernel") = "matern3", py::arg("log_sn") = std::log(0.1), py::arg("inference") = "exact",
           py::arg("neighbours") = 30, py::arg("ordering") = "maxmin", py::arg("vecchia_seed") = 1,
           py::arg("local_neighbours") = 0)
      .def_property_readonly("kernel", [](const Gp& g) { return g.model->kernel().name(); },
                             "the kernel's name (file-safe spelling)")
      .def_property_readonly("inference", [](const Gp& g) { return g.model->inference(); },
                             "'exact' or e.g. 'vecchia(m=30, maxmin)'")
      .def_property_readonly("hyper_names", [](const Gp& g) { return g.model->hyper_names(); })
      .def_property(
          "hyper", [](const Gp& g) { return g.model->hyper(); },
          [](Gp& g, const Eigen::VectorXd& h) {
            py::gil_scoped_release free;  // a fitted model conditions on its data again
            g.model->set_hyper(h);
          },
          "[kernel's log hyperparameters..., log sn]; setting it re-conditions a fitted GP")
      .def_property_readonly("fitted", [](const Gp& g) { return g.model->fitted(); })
      .def_property_readonly("size", [](const Gp& g) { return g.model->size(); }, "observations conditioned on")
      .def_property_readonly("jitter", [](const Gp& g) { return g.model->jitter(); },
                             "diagonal jitter the last conditioning needed (0 if none)")
      .def(
          "fit",
          [](Gp& g, const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
            check_points(X, "X");
            py::gil_scoped_release free;
            g.model->fit(X, y);
          },
          py::arg("X"), py::arg("y"),
          "Conditions on the data (X (n, 2) metres, y (n)) at the current hyperparameters. Raises\n"
          "CholeskyError if a covariance cannot be factorised.")
      .def(
          "optimize",
          [](Gp& g, const Eigen::MatrixXd& X, const Eigen::VectorXd& y, double max_factor, int max_iterations,
             int max_evaluations, double epsilon, double delta) {
            return optimise(g, X, y, fit_options(max_factor, max_iterations, max_evaluations, epsilon, delta), true);
          },
          py::arg("X"), py::arg("y"), py::arg("max_factor") = kFit.max_factor,
          py::arg("max_iterations") = kFit.max_iterations, py::arg("max_evaluations") = kFit.max_evaluations,
          py::arg("epsilon") = kFit.epsilon, py::arg("delta") = kFit.delta,
          "Type-II maximum likelihood, as gp_fit --optimize: L-BFGS-B on the NLML from the current\n"
          "hyperparameters, inside the box [old/max_factor, old*max_factor] per hyperparameter (3, the\n"
          "library's and the survey's: the 200 % box; 0 = no box, gp_fit's default), stopping once an\n"
          "iteration lowers the NLML by less than delta*|NLML|; then conditions on (X, y) at the best point.\n"
          "Returns a dict: start, hyper, lower, upper, start_nlml, nlml, evaluations, failed_evaluations, stop.")
      .def(
          "nlml",
          [](const Gp& g) {
            py::gil_scoped_release free;
            return g.model->nlml();
          },
          "Negative log marginal likelihood of the fitted data (the approximation's own for Vecchia).")
      .def(
          "nlml_gradient",
          [](const Gp& g) {
            py::gil_scoped_release free;
            return g.model->nlml_gradient();
          },
          "The NLML's gradient with respect to hyper.")
      .def(
          "predict",
          [](const Gp& g, const Eigen::MatrixXd& Xs, bool with_variance) {
            check_points(Xs, "Xs");
            gp::Prediction p;
            {
              py::gil_scoped_release free;
              p = g.model->predict(Xs, with_variance);
            }
            return prediction_dict(std::move(p));
          },
          py::arg("Xs"), py::arg("with_variance") = true,
          "The posterior at the rows of Xs (n, 2): a dict of arrays mean, var_latent (of f, negative\n"
          "round-off clipped to 0) and var_noisy (var_latent + sn^2); the variances are empty without\n"
          "with_variance (much cheaper).")
      .def(
          "predict_grid",
          [](const Gp& g, const field::Field& grid, bool with_variance) {
            const gp::GridGeometry geometry{grid.cols(), grid.rows(), grid.cell_size(), grid.x0(), grid.y0()};
            field::Field mean(grid.cols(), grid.rows(), grid.cell_size(), grid.x0(), grid.y0());
            std::optional<field::Field> var;
            {
              py::gil_scoped_release free;
              const Eigen::VectorXd mu = g.model->predict_grid_mean(geometry);
              std::copy(mu.data(), mu.data() + mu.size(), mean.values().begin());
              if (with_variance) {
                const gp::Prediction p = g.model->predict(geometry.centers(), true);
                var = mean;
                std::copy(p.var_latent.data(), p.var_latent.data() + p.var_latent.size(), var->values().begin());
              }
            }
            if (!var) return py::make_tuple(std::move(mean), py::none());
            return py::make_tuple(std::move(mean), std::move(*var));
          },
          py::arg("grid"), py::arg("with_variance") = false,
          "The posterior mean at every cell centre of `grid` (a Field: only its geometry is read), as a\n"
          "Field, through the lattice fast path for binned survey data; with_variance also the latent\n"
          "variance as a Field (else None). Returns (mean, variance).")
      .def(
          "posterior_covariance",
          [](const Gp& g, const Eigen::MatrixXd& Xs) {
            check_points(Xs, "Xs");
            py::gil_scoped_release free;
            return g.model->posterior_covariance(Xs);
          },
          py::arg("Xs"), "The joint latent posterior covariance at the rows of Xs (exact inference only).")
      .def("__copy__", [](const Gp& g) { return Gp{g.model->clone()}; })
      .def("__deepcopy__", [](const Gp& g, py::dict) { return Gp{g.model->clone()}; })
      .def("__repr__", [](const Gp& g) {
        return "GP(kernel='" + g.model->kernel().expression() + "', inference='" + g.model->inference() + "', n=" +
               std::to_string(g.model->size()) + ")";
      });
  m.def(
      "fit_hyperparameters",
      [](Gp& g, const Eigen::MatrixXd& X, const Eigen::VectorXd& y, double max_factor, int max_iterations,
         int max_evaluations, double epsilon, double delta) {
        return optimise(g, X, y, fit_options(max_factor, max_iterations, max_evaluations, epsilon, delta), false);
      },
      py::arg("gp"), py::arg("X"), py::arg("y"), py::arg("max_factor") = kFit.max_factor,
      py::arg("max_iterations") = kFit.max_iterations, py::arg("max_evaluations") = kFit.max_evaluations,
      py::arg("epsilon") = kFit.epsilon, py::arg("delta") = kFit.delta,
      "The survey's refit (docs/design.md §4.3) without changing `gp`: L-BFGS-B from gp's hyperparameters in\n"
      "the box of max_factor (3: each may change by at most 200 %), stopping once an iteration lowers the NLML\n"
      "by less than delta*|NLML|. Returns GP.optimize's dict.");
  m.def("random_half", &gp::random_half, py::arg("n"), py::arg("seed"),
        "The seeded random half of 0..n-1 (ascending) the survey's refits estimate on.");
  m.def(
      "local_grid_sd",
      [](const Gp& g, const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const field::Field& grid) {
        check_points(X, "X");
        field::Field sd(grid.cols(), grid.rows(), grid.cell_size(), grid.x0(), grid.y0());
        py::gil_scoped_release free;
        const gp::GridGeometry geometry{grid.cols(), grid.rows(), grid.cell_size(), grid.x0(), grid.y0()};
        const Eigen::VectorXd s = gp::local_grid_sd(*g.model, X, y, geometry);
        std::copy(s.data(), s.data() + s.size(), sd.values().begin());
        return sd;
      },
      py::arg("gp"), py::arg("X"), py::arg("y"), py::arg("grid"),
      "The latent posterior sd at every cell of `grid` from each cell's 24 nearest observations: what the\n"
      "survey's risk-aware plans add to the mean.");
}

}  // namespace safepath::python
