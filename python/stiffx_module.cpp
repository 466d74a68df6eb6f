// The Python module `stiffx` (issue #23): one thin pybind11 layer over crossval/, as the CLI
// (crossval/apps/stiffx_main.cpp) is: load_case, run_case, the sweep's per-pose path
// (crossval/stages/sweep.hpp, evaluate_sweep_pose) and run_sweep. No physics and no schema
// logic here: names, numbers and errors are converted, nothing else (README.md, "Python").
//
//   case = stiffx.load_case("cases/zhang2018_2rpu2spr_home.yaml")   # or YAML text
//   r = case.run(models=["analytic", "beam"], mesh="quick", convergence=0)
//   r.K["beam"]                       # 6×6 float64, an owned copy
//   case.stiffness({"alpha": 0.1}, model="beam")
//   case.sweep("fig4_alpha_beta")["beam"]["K"]   # (N, 6, 6)
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/dof_names.hpp"
#include "core/errors.hpp"
#include "crossval/case.hpp"
#include "crossval/condensed_builder.hpp"
#include "crossval/output/results_json.hpp"
#include "crossval/run.hpp"
#include "crossval/schema/limits.hpp"
#include "crossval/schema/sweep_design.hpp"
#include "crossval/stages/sweep.hpp"

namespace py = pybind11;
using namespace stiffx;
using namespace stiffx::crossval;

namespace {

// The exception classes, created at import (module init) and alive as long as the module.
py::handle g_error, g_case_error;

/// Raises the Python form of a stiffx error: stiffx.CaseError (with .file, .line, .field) for
/// an InputError, stiffx.Error for any other stiffx::Error; the message is the CLI's (with the
/// case-file places of the joints and limbs it names, as stiffx_main.cpp's run_one, when the
/// case is known). Anything else is rethrown for pybind11's own translation.
[[noreturn]] void raise_stiffx(std::exception_ptr e, const Case* c) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    py::object err = g_case_error(c ? with_places(*c, x.what()) : std::string(x.what()));
    err.attr("file") = x.file();
    err.attr("line") = x.line();
    err.attr("field") = x.field();
    PyErr_SetObject(g_case_error.ptr(), err.ptr());
  } catch (const Error& x) {
    PyErr_SetString(g_error.ptr(), (c ? with_places(*c, x.what()) : std::string(x.what())).c_str());
  }
  throw py::error_already_set();
}

/// Raises stiffx.Error with `message`.
[[noreturn]] void raise_error(const std::string& message) {
  PyErr_SetString(g_error.ptr(), message.c_str());
  throw py::error_already_set();
}

/// Runs f() without the GIL and raises its stiffx error, if any, with the GIL held again.
/// Why that is safe: f touches no Python object. The callers pass only C++ values: the
/// immutable crossval::Case (kept alive by a shared_ptr copy the caller holds for the call),
/// options, and workspaces that belong to one PyCase and are locked by its mutex. A case run is a
/// value with no hidden state (docs/architecture.md, "Data flow"); gmsh's global state is
/// serialized by meshes/gmsh_mesher.cpp. So other Python threads, and other solves, may run
/// meanwhile.
template <class F>
auto without_gil(const Case* c, F&& f) -> decltype(f()) {
  std::exception_ptr err;
  {
    py::gil_scoped_release nogil;
    try {
      return f();
    } catch (const Error&) {
      err = std::current_exception();
    }
  }
  raise_stiffx(err, c);
}

/// An owned 6×6 float64 copy (row i, column j is M(i, j)).
py::array_t<double> matrix(const Mat6& M) {
  py::array_t<double> a({6, 6});
  auto r = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < 6; ++i)
    for (py::ssize_t j = 0; j < 6; ++j) r(i, j) = M(i, j);
  return a;
}

/// nlohmann JSON as Python objects, through Python's json module (exact for doubles: both
/// sides print and read the shortest round-trip form).
py::object python_of(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

ModelKind model_named(const std::string& name) {
  const auto m = parse_model_kind(name);
  if (!m) {
    std::string all;
    for (ModelKind k : kModelKinds) all += std::string(all.empty() ? "" : ", ") + to_string(k);
    throw py::value_error("unknown model '" + name + "' (expected one of " + all + ")");
  }
  return *m;
}

std::array<bool, kModelKindCount> model_set(const std::vector<std::string>& names) {
  std::array<bool, kModelKindCount> s{};
  if (names.empty()) throw py::value_error("expected at least one model, found an empty list");
  for (const auto& n : names) {
    const ModelKind m = model_named(n);
    if (s[index_of(m)]) throw py::value_error("expected each model once, found '" + n + "' twice");
    s[index_of(m)] = true;
  }
  return s;
}

MeshLevel mesh_named(const std::string& name) {
  const auto l = parse_mesh_level(name);
  if (!l)
    throw py::value_error("unknown mesh level '" + name + "' (expected quick, default, fine)");
  return *l;
}

/// The per-pose fast path of one model (Case.stiffness): the sweep's options and workspaces,
/// kept between calls, so the beam model's symbolic analysis is reused from pose to pose. The
/// mutex serializes calls on one case from several Python threads (the GIL is released).
struct PoseEvaluator {
  SweepOptions options;
  RunOptions run_options;
  SuperElementCache condensed;  ///< solid_condensed: each segment condensed once per case
  SweepWorkspaces workspaces;
  std::mutex mutex;
};

/// A loaded case: the immutable crossval::Case and the per-model fast-path state.
struct PyCase {
  std::shared_ptr<const Case> c;
  /// By mesh level (quick, standard, fine) and model.
  std::array<std::array<std::shared_ptr<PoseEvaluator>, kModelKindCount>, 3> evaluators{};
  std::mutex evaluators_mutex;
};

/// What Case.run returns: the first pose's results as numpy arrays and Python values.
struct PyResult {
  py::dict K, C, status, modes, mode_twists;
  py::list checks;
  py::object json;  ///< results.json as Python objects
};

std::shared_ptr<PyCase> load(const py::object& source) {
  const std::string s = py::str(py::module_::import("os").attr("fspath")(source));
  auto pc = std::make_shared<PyCase>();
  // A string that names no file and spans lines is YAML text; anything else a path (a missing
  // file then gets the CLI's error).
  std::error_code ec;  // a long text is no file name (ENAMETOOLONG): not an error here
  const bool text = s.find('\n') != std::string::npos && !std::filesystem::exists(s, ec);
  pc->c = without_gil(nullptr, [&] {
    return std::make_shared<const Case>(text ? load_case_from_string(s, "<string>") : load_case(s));
  });
  return pc;
}

PyResult result_of(const CaseRun& run) {
  PyResult r;
  const PoseRun& p = run.first();
  for (ModelKind m : kModelKinds) {
    const ModelResult& mr = p.model(m);
    const char* name = to_string(m);
    r.status[name] = mr.status.text();
    if (mr.available()) {
      r.K[name] = matrix(mr.K);
      r.C[name] = matrix(mr.C);
    }
    if (!p.modal || !p.modal->model(m).available) continue;
    const auto& modes = p.modal->model(m).modes;
    py::array_t<double> f(static_cast<py::ssize_t>(modes.size()));
    py::array_t<double> tw({static_cast<py::ssize_t>(modes.size()), py::ssize_t{6}});
    auto fr = f.mutable_unchecked<1>();
    auto twr = tw.mutable_unchecked<2>();
    for (std::size_t i = 0; i < modes.size(); ++i) {
      fr(static_cast<py::ssize_t>(i)) = modes[i].frequency_hz;
      for (int k = 0; k < 6; ++k) twr(static_cast<py::ssize_t>(i), k) = modes[i].platform_twist[k];
    }
    r.modes[name] = f;
    r.mode_twists[name] = tw;
  }
  r.json = python_of(results_json(run));
  r.checks = r.json["checks"];
  return r;
}

PyResult run(const PyCase& pc, const std::vector<std::string>& models, const std::string& mesh,
             int convergence, int modes) {
  RunOptions opt;  // the defaults of `stiffx run` (crossval/apps/stiffx_main.cpp)
  opt.models = model_set(models);
  opt.mesh_level = mesh_named(mesh);
  if (convergence == 1 || convergence == 2 || convergence < 0 || convergence > 6)
    throw py::value_error("convergence: need 0 or 3 to 6 levels, got " +
                          std::to_string(convergence));
  opt.convergence_levels = convergence;
  if (modes < -1 || modes > schema::kMaxModes)  // as `stiffx run --modes` (apps/cli_checks.cpp)
    throw py::value_error("modes: expected -1 (the case's modal.modes), 0 or at most " +
                          std::to_string(schema::kMaxModes) + " natural modes, found " +
                          std::to_string(modes));
  opt.modes = modes;
  const std::shared_ptr<const Case> c = pc.c;
  const CaseRun run = without_gil(c.get(), [&] { return run_case(*c, opt); });
  return result_of(run);
}

PoseEvaluator& evaluator(PyCase& pc, ModelKind m, MeshLevel level) {
  std::lock_guard<std::mutex> lock(pc.evaluators_mutex);
  auto& e = pc.evaluators[static_cast<std::size_t>(level)][index_of(m)];
  if (!e) {
    e = std::make_shared<PoseEvaluator>();
    e->options.models = {};
    e->options.models[index_of(m)] = true;
    e->options.mesh_level = level;
    e->run_options = sweep_run_options(e->options);
    e->workspaces.cache = &e->condensed;
  }
  return *e;
}

/// The pose coordinates a case's poses give (its first pose's, in x y z α β γ order): the
/// entries of an array pose.
std::vector<std::string> pose_coordinates(const Case& c) {
  std::vector<std::string> out;
  for (const char* k : kPoseCoordinateNames)
    if (c.poses.front().given.count(k)) out.push_back(k);
  return out;
}

std::map<std::string, double> pose_of(const Case& c, const py::object& pose) {
  std::map<std::string, double> given;
  if (py::isinstance<py::dict>(pose)) {
    for (const auto& [k, v] : pose.cast<py::dict>()) {
      const std::string name = py::str(k);
      bool known = false;
      for (const char* n : kPoseCoordinateNames) known = known || name == n;
      if (!known)
        throw py::value_error("pose: unknown coordinate '" + name +
                              "' (expected x, y, z [m], alpha, beta, gamma [rad])");
      given[name] = v.cast<double>();
    }
  } else {
    const auto names = pose_coordinates(c);
    const auto a = py::array_t<double, py::array::forcecast>::ensure(pose);
    if (!a || a.ndim() != 1 || a.size() != static_cast<py::ssize_t>(names.size()))
      throw py::value_error("pose: expected a dict of coordinates or an array of " +
                            std::to_string(names.size()) + " values (case.pose_coordinates)");
    for (std::size_t i = 0; i < names.size(); ++i) given[names[i]] = a.at(i);
  }
  for (const auto& [k, v] : given)
    if (!std::isfinite(v)) throw py::value_error("pose: coordinate '" + k + "' is not finite");
  return given;
}

py::array_t<double> stiffness(PyCase& pc, const py::object& pose, const std::string& model,
                              const std::string& mesh) {
  const ModelKind m = model_named(model);
  if (m == ModelKind::paper_matrix)  // as in sweeps (SweepOptions::models)
    throw py::value_error("the printed matrix holds at the pose it is printed for: use run()");
  const std::map<std::string, double> given = pose_of(*pc.c, pose);
  PoseEvaluator& e = evaluator(pc, m, mesh_named(mesh));
  const std::shared_ptr<const Case> c = pc.c;
  const SweepPoint p = without_gil(c.get(), [&] {
    std::lock_guard<std::mutex> lock(e.mutex);
    const auto spec = schema::sweep_pose(*c, given, "python");
    return evaluate_sweep_pose(*c, *spec, 0, e.options, e.run_options, e.workspaces);
  });
  if (!p.placed) raise_error(with_places(*c, p.status));
  const SweepModelValue& v = p.model(m);
  if (!v.available()) raise_error(with_places(*c, model + " model: " + v.status.text()));
  return matrix(v.K);
}

const SweepSpec& sweep_named(const Case& c, const std::string& name) {
  std::string all;
  for (const auto& s : c.sweeps) {
    if (s.name == name) return s;
    all += std::string(all.empty() ? "" : ", ") + s.name;
  }
  throw py::value_error("case '" + c.name + "' has no sweep '" + name + "' (it has: " + all + ")");
}

py::dict sweep_model(const SweepRun& r, ModelKind m) {
  const auto n = static_cast<py::ssize_t>(r.points.size());
  py::array_t<double> K({n, py::ssize_t{6}, py::ssize_t{6}}),
      C({n, py::ssize_t{6}, py::ssize_t{6}});
  py::array_t<bool> ok(n);
  const auto& cols = sweep_columns();
  std::vector<py::array_t<double>> idx;  // one array each (a copy of an array_t shares it)
  for (std::size_t k = 0; k < cols.size(); ++k) idx.emplace_back(n);
  auto Kr = K.mutable_unchecked<3>();
  auto Cr = C.mutable_unchecked<3>();
  auto okr = ok.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const SweepModelValue& v = r.points[static_cast<std::size_t>(i)].model(m);
    okr(i) = v.available();
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        Kr(i, a, b) = v.available() ? v.K(a, b) : std::nan("");
        Cr(i, a, b) = v.available() ? v.C(a, b) : std::nan("");
      }
    const std::vector<double> vals = sweep_values(r.points[static_cast<std::size_t>(i)], m);
    for (std::size_t k = 0; k < cols.size(); ++k) idx[k].mutable_at(i) = vals[k];
  }
  py::dict d;
  d["K"] = K;
  d["C"] = C;
  d["ok"] = ok;
  for (std::size_t k = 0; k < cols.size(); ++k) d[cols[k].name.c_str()] = idx[k];
  return d;
}

py::dict sweep(const PyCase& pc, const std::string& name, const std::vector<std::string>& models,
               const std::string& mesh, int threads) {
  const SweepSpec& s = sweep_named(*pc.c, name);
  SweepOptions o;
  o.models = model_set(models);
  o.mesh_level = mesh_named(mesh);
  o.n_threads = threads;
  const std::shared_ptr<const Case> c = pc.c;
  const SweepRun r = without_gil(c.get(), [&] { return run_sweep(*c, s, o); });
  const auto n = static_cast<py::ssize_t>(r.points.size());
  py::array_t<double> x({n, py::ssize_t{6}});
  py::array_t<bool> placed(n);
  py::list status, poses;
  for (py::ssize_t i = 0; i < n; ++i) {
    const SweepPoint& p = r.points[static_cast<std::size_t>(i)];
    // The coordinates the point gives, as given (the solved ones may differ by an ulp), so
    // that Case.stiffness(poses[i]) evaluates the very same pose.
    poses.append(py::cast(s.points.at(static_cast<std::size_t>(p.index)).pose->given));
    for (int k = 0; k < 6; ++k) x.mutable_at(i, k) = p.coordinates[k];
    placed.mutable_at(i) = p.placed;
    status.append(p.status);
  }
  py::dict out;
  out["coordinates"] = x;
  out["placed"] = placed;
  out["status"] = status;
  out["poses"] = poses;
  out["seconds"] = r.seconds;  // wall time of run_sweep alone (the C++ evaluation)
  out["n_threads"] = r.n_threads;
  for (ModelKind m : kModelKinds)
    if (o.models[index_of(m)]) out[to_string(m)] = sweep_model(r, m);
  return out;
}

void define_exceptions(py::module_& m) {
  const auto make = [&](const char* name, PyObject* base, const char* doc) {
    py::object cls = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc((std::string("stiffx.") + name).c_str(), doc, base, nullptr));
    m.attr(name) = cls;
    return cls.release();
  };
  g_error = make("Error", PyExc_RuntimeError,
                 "A stiffx error: a mechanism, a singular model, a solver failure.");
  g_case_error = make("CaseError", g_error.ptr(),
                      "Bad input in a case: .file, .line (0: unknown), .field ('' if none); the "
                      "message is what the stiffx CLI prints.");
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const Error&) {
      try {
        raise_stiffx(p, nullptr);
      } catch (py::error_already_set& e) {
        e.restore();
      }
    }
  });
}

void define_case(py::module_& m) {
  py::class_<PyCase, std::shared_ptr<PyCase>>(m, "Case", "A loaded, validated case (SI units).")
      .def_property_readonly("name", [](const PyCase& p) { return p.c->name; })
      .def_property_readonly("title", [](const PyCase& p) { return p.c->title; })
      .def_property_readonly("file", [](const PyCase& p) { return p.c->file; })
      .def_property_readonly("pose_coordinates",
                             [](const PyCase& p) { return pose_coordinates(*p.c); })
      .def_property_readonly("home_pose", [](const PyCase& p) { return p.c->poses.front().given; })
      .def_property_readonly("sweeps",
                             [](const PyCase& p) {
                               std::vector<std::string> n;
                               for (const auto& s : p.c->sweeps) n.push_back(s.name);
                               return n;
                             })
      .def("run", &run,
           py::arg("models") = std::vector<std::string>{"analytic", "beam", "solid", "paper_method",
                                                        "paper_matrix"},
           py::arg("mesh") = "default", py::arg("convergence") = 3, py::arg("modes") = -1,
           "Runs the case as `stiffx run` does (the same defaults) and returns a Result.")
      .def("stiffness", &stiffness, py::arg("pose"), py::arg("model") = "analytic",
           py::arg("mesh") = "default",
           "K (6×6) at a pose given as a dict of coordinates (SI) overriding the home pose, or "
           "an array of values of pose_coordinates, by a sweep point's path (analytic, "
           "paper_method, beam, solid_condensed, solid); the solver workspace and condensed "
           "segments are kept between calls.")
      .def("sweep", &sweep, py::arg("name"),
           py::arg("models") = std::vector<std::string>{"analytic", "paper_method", "beam"},
           py::arg("mesh") = "default", py::arg("threads") = 0,
           "Runs one of the case's sweeps (as `stiffx sweep --sweep NAME`) into numpy arrays.");
}

void define_result(py::module_& m) {
  py::class_<PyResult>(m, "Result", "The first pose's results of Case.run.")
      .def_readonly("K", &PyResult::K, "model -> 6×6 K (available models only)")
      .def_readonly("C", &PyResult::C, "model -> 6×6 C = K⁻¹")
      .def_readonly("status", &PyResult::status, "model -> status text")
      .def_readonly("modes", &PyResult::modes, "model -> natural frequencies [Hz]")
      .def_readonly("mode_twists", &PyResult::mode_twists, "model -> (n, 6) platform twists")
      .def_readonly("checks", &PyResult::checks, "the checks, as in results.json")
      .def_readonly("json", &PyResult::json, "results.json as Python objects");
}

}  // namespace

PYBIND11_MODULE(stiffx, m) {
  m.doc() = "stiffx: the platform stiffness of parallel manipulators (README.md, \"Python\").";
  define_exceptions(m);
  define_case(m);
  define_result(m);
  m.def("load_case", &load, py::arg("path_or_yaml_text"),
        "Loads a case file (a path), or YAML text; raises CaseError on bad input.");
}
