// SPDX-License-Identifier: Apache-2.0
// The Python module `asmplan`: the planning API of src/planning/ for notebooks and scripts
// (docs/python.md). Results are plain Python values (dicts and lists, the same keys as the
// CLI's --json output); errors are Python exceptions carrying the CLI's messages.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "util/file.hpp"
#include "util/version.hpp"
#include "util/errors.hpp"
#include "util/data_paths.hpp"
#include "planning/cad_import.hpp"
#include "planning/listings.hpp"
#include "planning/planner.hpp"
#include "planning/program_check.hpp"
#include "planning/report.hpp"
#include "planning/sources.hpp"
#include "python/docstrings.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace asmplan {
// A path argument: a str or an os.PathLike such as pathlib.Path, as Python's own open() takes.
struct PathArg {
    std::string text;
};
}  // namespace asmplan

namespace pybind11::detail {
template <>
struct type_caster<asmplan::PathArg> {
    PYBIND11_TYPE_CASTER(asmplan::PathArg, const_name("str | os.PathLike[str]"));
    bool load(handle source, bool) {
        if (!PyUnicode_Check(source.ptr()) && !hasattr(source, "__fspath__")) return false;
        PyObject* text = PyOS_FSPath(source.ptr());
        if (!text) {
            PyErr_Clear();
            return false;
        }
        const object owned = reinterpret_steal<object>(text);
        if (!PyUnicode_Check(owned.ptr())) return false;  // a bytes path: asmplan's paths are text
        value.text = owned.cast<std::string>();
        return true;
    }
    static handle cast(const asmplan::PathArg& path, return_value_policy, handle) {
        return PyUnicode_FromString(path.text.c_str());
    }
};
}  // namespace pybind11::detail

namespace asmplan {
namespace {

// How Python spells a field of a request (util/errors.hpp's FieldMessage): the keyword
// argument itself, `time_limit`: the request fields are named as the keywords are.
std::string keyword_spelling(const std::string& field) { return field; }

// The path's text; an embedded NUL (which the operating system would cut the path at) is refused.
std::string path_text(const PathArg& path, const std::string& keyword) {
    if (path.text.find('\0') != std::string::npos) throw RequestError(keyword, "a path may not contain a NUL character");
    return path.text;
}

std::string path_text(const std::optional<PathArg>& path, const std::string& keyword) {
    return path ? path_text(*path, keyword) : std::string();
}

// Runs `work` (a search) on a thread of its own while this thread, holding the interpreter's
// lock between waits, lets Python's signal handlers run: Ctrl-C sets `stop`, the search ends
// with its best so far, and `finish` turns that into the value KeyboardInterrupt carries as
// `.result`. Progress callbacks take the lock from the search's thread.
template <class Result>
Result interruptible(
    std::atomic<bool>& stop, const std::function<Result()>& work, const std::function<py::object(const Result&)>& finish,
    const char* message = "interrupted: the search stopped at the request; .result holds the best found so far") {
    std::optional<Result> result;
    std::exception_ptr error;
    bool interrupted = false;
    std::atomic<bool> done{false};
    std::thread worker([&] {
        try {
            result = work();
        } catch (...) {
            error = std::current_exception();
        }
        done = true;
    });
    while (!done) {
        {
            py::gil_scoped_release release;
            for (int k = 0; k < 50 && !done; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        if (!interrupted && PyErr_CheckSignals() != 0) {
            // The handler raised (KeyboardInterrupt for SIGINT): stop the search, keep its best.
            PyErr_Clear();
            interrupted = true;
            stop = true;
        }
    }
    {
        py::gil_scoped_release release;
        worker.join();
    }
    // Interrupted before a result: the work gave up at the request (an import's child killed).
    if (interrupted && !result) {
        PyErr_SetString(PyExc_KeyboardInterrupt, "interrupted");
        throw py::error_already_set();
    }
    if (error) std::rethrow_exception(error);
    if (interrupted) {
        py::object exception = py::module_::import("builtins").attr("KeyboardInterrupt")(message);
        exception.attr("result") = finish(*result);
        PyErr_SetObject(PyExc_KeyboardInterrupt, exception.ptr());
        throw py::error_already_set();
    }
    return std::move(*result);
}

py::object to_python(const json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// `field` names the argument in errors: NaN and infinity, which a product file cannot hold, and
// values that are not JSON data are refused as the file reader refuses them.
json from_python(const py::handle& value, const std::string& field) {
    // numpy arrays and scalars become lists and numbers first, so json.dumps takes them.
    const py::object numpy_default = py::module_::import("builtins").attr("eval")(
        "lambda o: o.tolist() if hasattr(o, 'tolist') else (_ for _ in ()).throw(TypeError(f'{type(o).__name__} is not "
        "JSON data'))");
    std::string text;
    try {
        text = py::module_::import("json")
                   .attr("dumps")(value, py::arg("default") = numpy_default, py::arg("allow_nan") = false)
                   .cast<std::string>();
    } catch (py::error_already_set& e) {
        if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError)) throw;
        const std::string why = e.matches(PyExc_ValueError) ? "holds NaN or infinity, which are not numbers a product holds"
                                                            : e.value().attr("__str__")().cast<std::string>();
        throw ValidationError(fmt::format("{}: {}", field, why));
    }
    return json::parse(text);
}

// The problem, compiled once per product object and shared by every call on it.
struct PyProduct {
    Product product;
    std::shared_ptr<const Problem> problem;
    std::shared_ptr<const CadAssembly> geometry;  // a STEP file's meshes: its parts in the collision check

    explicit PyProduct(Product p, std::shared_ptr<const CadAssembly> g = nullptr)
        : product(std::move(p)), problem(std::make_shared<Problem>(compile_problem(product))), geometry(std::move(g)) {}
};

// A product JSON file, a TSPLIB .sop file or a STEP assembly (imported with the defaults).
PyProduct load_product(const PathArg& path) {
    std::shared_ptr<const CadAssembly> geometry;
    Product product = read_product(ProductSource{path_text(path, "path"), {}, {}}, &geometry);
    return PyProduct(std::move(product), std::move(geometry));
}

// A STEP assembly with the import's options (docs/cad-import.md).
PyProduct import_cad_file(const PathArg& path, double tolerance, const std::string& base, double density, int threads,
                          const std::string& subassemblies, const std::string& unit, const std::string& up,
                          double overlap_tolerance, const std::string& codepage) {
    CadImportRequest request;
    request.codepage = codepage;
    request.options.overlap_tolerance = overlap_tolerance;
    request.unit = unit;
    request.up = up;
    request.path = path_text(path, "path");
    request.options.tolerance = tolerance;
    request.options.base_part = base;
    request.options.default_density = density;
    request.options.threads = threads;
    request.subassemblies = subassemblies;
    // Ctrl-C kills the child that reads the file (cad/step_reader.hpp), and is KeyboardInterrupt.
    std::atomic<bool> stop{false};
    request.options.mesh.limits.stop = &stop;
    std::vector<std::string> warnings;
    PyProduct product = interruptible<PyProduct>(
        stop,
        [&] {
            CadImportOutcome outcome = import_cad_product(request);
            warnings = outcome.warnings;
            return PyProduct(std::move(outcome.product));
        },
        [](const PyProduct& imported) { return py::cast(imported); },
        "interrupted after the import had ended; .result holds the product");
    for (const std::string& w : warnings)
        if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
    return product;
}

PyProduct load_product_from_db(const PathArg& db, const std::string& name) {
    return PyProduct(read_product(ProductSource{"", path_text(db, "db"), name}));
}

PyProduct product_from_dict(const py::dict& document, const std::string& source, const PathArg& base_dir) {
    return PyProduct(parse_product_document(from_python(document, "document").dump(), source, path_text(base_dir, "base_dir")));
}

// A product from lists or numpy arrays: the same reader and checks as a product file.
PyProduct product_from_arrays(const std::string& name, const py::object& precedence, const py::object& tools,
                              const py::object& directions, const py::object& names, const py::object& base,
                              const py::object& stability, const py::object& interference, const py::object& contact,
                              const py::object& transition_cost) {
    // The name is also the source that messages start with: a NUL would cut them short.
    if (name.find('\0') != std::string::npos) throw RequestError("name", "contains a NUL character");
    json doc = {{"format", "asmplan-product"}, {"version", product_document_version()}, {"name", name}};
    doc["precedence"] = from_python(precedence, "precedence");
    if (!doc["precedence"].is_array()) throw ValidationError("precedence: expected an n x n matrix (a list of lists or a numpy array)");
    const std::size_t n = doc["precedence"].size();
    const json tool_list = tools.is_none() ? json::array() : from_python(tools, "tools");
    const json direction_list = directions.is_none() ? json::array() : from_python(directions, "directions");
    const json name_list = names.is_none() ? json::array() : from_python(names, "names");
    auto check_length = [n](const json& list, const char* field) {
        if (!list.is_array() || (!list.empty() && list.size() != n))
            throw ValidationError(fmt::format("{}: expected one entry per part ({}), got {}", field, n, list.dump()));
    };
    check_length(tool_list, "tools");
    check_length(direction_list, "directions");
    check_length(name_list, "names");
    // A part id, as the file's "base": true on that part.
    int base_id = 0;
    if (!base.is_none()) {
        if (!py::isinstance<py::int_>(base) || py::isinstance<py::bool_>(base))
            throw RequestError("base", fmt::format("expected a part id, got {}",
                                                   py::str(py::type::of(base).attr("__name__")).cast<std::string>()));
        const long long id = base.cast<long long>();
        if (id < 1 || id > static_cast<long long>(n))
            throw RequestError("base", fmt::format("part id {} is not in [1, {}]", id, n));
        base_id = static_cast<int>(id);
    }
    json parts = json::array();
    for (std::size_t k = 0; k < n; ++k) {
        json part = {{"id", k + 1}};
        if (!name_list.empty()) part["name"] = name_list[k];
        if (!tool_list.empty()) part["tools"] = tool_list[k];
        if (!direction_list.empty()) part["directions"] = direction_list[k];
        if (base_id == static_cast<int>(k + 1)) part["base"] = true;
        parts.push_back(part);
    }
    doc["parts"] = parts;
    if (!stability.is_none()) doc["stability"] = from_python(stability, "stability");
    if (!interference.is_none()) doc["interference"] = from_python(interference, "interference");
    if (!contact.is_none()) doc["contact"] = from_python(contact, "contact");
    if (!transition_cost.is_none()) doc["transition_cost"] = from_python(transition_cost, "transition_cost");
    doc["provenance"] = {{"source", "built in Python with asmplan.product_from_arrays"}};
    return PyProduct(parse_product_document(doc.dump(), name, "."));
}

py::dict check(const PyProduct& p) { return to_python(to_json(check_report(p.product))); }

py::dict py_evaluate(const PyProduct& p, const std::vector<int>& ids, const std::vector<std::string>& objectives) {
    return to_python(to_json(*p.problem, evaluate_sequence(*p.problem, {ids, objectives})));
}

// Calls a Python function on every improvement; a Python error stops the run and is raised
// after it.
class PythonProgress final : public Observer {
public:
    PythonProgress(py::object callback, std::atomic<bool>& stop) : callback_(std::move(callback)), stop_(stop) {}
    void on_improvement(const HistoryPoint& h) override {
        if (callback_.is_none() || error_) return;
        py::gil_scoped_acquire gil;
        try {
            callback_(h.evaluations, h.seconds, h.best_cost);
        } catch (...) {
            error_ = std::current_exception();
            stop_ = true;
        }
    }
    void rethrow() const {
        if (error_) std::rethrow_exception(error_);
    }

private:
    py::object callback_;
    std::atomic<bool>& stop_;
    std::exception_ptr error_;
};

SolverOptions solver_options(std::uint64_t seed, const std::map<std::string, py::object>& params, const std::string& preset,
                             int list, int best, int threads) {
    SolverOptions o;
    o.seed = seed;
    o.preset = preset;
    o.max_solutions = list;
    o.best_count = best;
    o.threads = threads;
    // A value is given as Python writes it (str(0.5) is "0.5"); the registry checks it.
    for (const auto& [key, value] : params) o.params[key] = py::str(value).cast<std::string>();
    return o;
}

py::dict py_solve(const PyProduct& p, const std::string& algorithm, const std::string& objective, std::uint64_t seed,
                  const std::map<std::string, py::object>& params, const std::string& preset, double time_limit,
                  std::uint64_t max_evaluations, std::uint64_t max_iterations, int list, int best, int threads, bool history,
                  const py::object& progress) {
    std::atomic<bool> stop_now{false};
    PythonProgress observer(progress, stop_now);
    SolveRequest request;
    request.algorithm = algorithm;
    request.objective = objective;
    request.options = solver_options(seed, params, preset, list, best, threads);
    request.stop.max_seconds = time_limit;
    request.stop.max_evaluations = max_evaluations;
    request.stop.max_iterations = max_iterations;
    request.stop.stop_now = &stop_now;
    request.observer = &observer;
    const SolveOutcome outcome = interruptible<SolveOutcome>(
        stop_now, [&] { return asmplan::solve(*p.problem, request); },
        [&](const SolveOutcome& best) { return to_python(to_json(*p.problem, best, history)); });
    observer.rethrow();
    return to_python(to_json(*p.problem, outcome, history));
}

// Parameters as solve takes them, {"key": value} or {"algo.key": value}, as `key=value` texts.
std::vector<std::string> parameter_texts(const py::object& params) {
    if (params.is_none()) return {};
    if (!py::isinstance<py::dict>(params))
        throw RequestError("params", "expected a dict such as {\"population\": 50} or {\"ga.population\": 50}");
    std::vector<std::string> texts;
    for (const auto& [key, value] : params.cast<py::dict>())
        texts.push_back(py::str(key).cast<std::string>() + "=" + py::str(value).cast<std::string>());
    return texts;
}

py::dict py_compare(const PyProduct& p, const std::vector<std::string>& algorithms, const std::string& objective, int runs,
                    std::uint64_t seed, int threads, const py::object& params, const std::string& preset, double time_limit,
                    std::uint64_t max_evaluations, bool history, const py::object& progress) {
    CompareRequest request;
    request.objective = objective;
    request.config.algorithms = algorithms;
    request.config.runs = runs;
    request.config.base_seed = seed;
    request.config.threads = threads;
    request.config.params = parameter_texts(params);
    request.config.preset = preset;
    request.config.stop.max_seconds = time_limit;
    request.config.stop.max_evaluations = max_evaluations;
    std::mutex mutex;
    std::exception_ptr error;
    if (!progress.is_none())
        request.progress = [&](int done, int total, double best) {
            py::gil_scoped_acquire gil;
            std::lock_guard<std::mutex> lock(mutex);
            if (error) return;
            try {
                progress(done, total, best);
            } catch (...) {
                error = std::current_exception();
            }
        };
    std::atomic<bool> stop_now{false};
    request.config.stop.stop_now = &stop_now;
    const CompareOutcome outcome = interruptible<CompareOutcome>(
        stop_now, [&] { return asmplan::compare(*p.problem, request); },
        [&](const CompareOutcome& done) { return to_python(to_json(*p.problem, done, history)); });
    if (error) std::rethrow_exception(error);
    return to_python(to_json(*p.problem, outcome, history));
}

ResourceCatalogue catalogue_from(const std::optional<PathArg>& path) { return find_catalogue({}, path_text(path, "catalogue")); }

py::tuple select_tools_for(const PyProduct& p, const std::optional<PathArg>& catalogue, double mu, bool allow_unassigned,
                           const std::optional<PathArg>& rules) {
    const ToolSelection chosen =
        select_tools(p.product, catalogue_from(catalogue), {path_text(rules, "rules"), mu, allow_unassigned});
    return py::make_tuple(PyProduct(chosen.product), to_python(to_json(chosen)));
}

// A finished plan: its pieces as Python values, its programs and report as files on request.
struct PyPlan {
    PlanResult result;

    py::dict to_dict() const { return to_python(plan_result_to_json(result)); }
    std::map<std::string, std::string> programs() const {
        std::map<std::string, std::string> files;
        for (const auto& f : result.execution.files) files[f.name] = f.content;
        return files;
    }
    // As the CLI writes them: the job set whole or not at all.
    std::vector<std::string> write_programs(const PathArg& dir) const {
        std::vector<NamedText> set;
        set.reserve(result.execution.files.size());
        for (const auto& f : result.execution.files) set.push_back({f.name, f.content});
        return write_file_set_atomic(path_text(dir, "directory"), set);
    }
    std::string report_html() const {
        return asmplan::report_html(
            result, {result.product.source.empty() ? "product '" + result.product.name + "'" : result.product.source,
                     "Python: asmplan.Plan.report_html()"});
    }
    void write_report(const PathArg& path) const { write_product_output(path_text(path, "path"), report_html(), result.product); }
};

PyPlan py_plan(const PyProduct& p, const std::string& algorithm, const std::string& objective, std::uint64_t seed, bool select,
               const std::optional<PathArg>& catalogue, double mu, bool allow_unassigned, const std::optional<PathArg>& workcell,
               const std::string& dialect, const std::string& date, int best, int threads, bool check_collisions,
               std::uint64_t motion_seed) {
    PlanRequest request;
    if (select) {
        request.catalogue = catalogue_from(catalogue);
        request.tools = {"", mu, allow_unassigned};
    }
    request.solve.algorithm = algorithm;
    request.solve.objective = objective;
    request.solve.options.seed = seed;
    request.solve.options.best_count = best;
    request.solve.options.threads = threads;
    request.program = {require_workcell(p.product, path_text(workcell, "workcell")),
                       dialect,
                       date,
                       "",
                       check_collisions,
                       motion_seed,
                       p.geometry};
    std::atomic<bool> stop_now{false};
    request.solve.stop.stop_now = &stop_now;
    PyPlan out;
    out.result = interruptible<PlanResult>(
        stop_now, [&] { return asmplan::plan(p.product, request); },
        [](const PlanResult& done) { return py::cast(PyPlan{done}); });
    return out;
}

py::dict py_pareto(const PyProduct& p, const std::string& criteria, const std::string& algorithm, std::uint64_t seed,
                   const std::map<std::string, py::object>& params, double time_limit, std::uint64_t max_evaluations,
                   const std::optional<PathArg>& workcell) {
    ParetoRequest request;
    request.criteria = criteria;
    request.algorithm = algorithm;
    request.seed = seed;
    for (const auto& [key, value] : params) request.params[key] = py::str(value).cast<std::string>();
    request.stop.max_seconds = time_limit;
    request.stop.max_evaluations = max_evaluations;
    if (const auto cell = find_workcell(p.product, path_text(workcell, "workcell")))
        request.program = ProgramRequest{*cell, "", "2000/01/01 00:00", ""};
    std::atomic<bool> stop_now{false};
    request.stop.stop_now = &stop_now;
    const ParetoOutcome outcome = interruptible<ParetoOutcome>(
        stop_now, [&] { return pareto_front(*p.problem, request); },
        [&](const ParetoOutcome& front) { return to_python(to_json(*p.problem, front)); });
    return to_python(to_json(*p.problem, outcome));
}

std::string py_report(const PyProduct& p, const std::optional<std::vector<int>>& sequence, const std::string& objective,
                      const std::optional<PathArg>& workcell, const py::object& comparison, const std::string& pareto) {
    ReportRequest request;
    request.pareto = pareto;
    if (sequence) request.sequence = sequence_from_ids(*p.problem, *sequence);
    request.objective = objective;
    request.workcell = find_workcell(p.product, path_text(workcell, "workcell"));
    if (!comparison.is_none()) request.comparison = from_python(comparison, "comparison");
    request.source = {p.product.source.empty() ? "product '" + p.product.name + "'" : p.product.source,
                      "Python: asmplan.Product.report()"};
    return report_html(*p.problem, request);
}

py::dict py_check_program(const PathArg& path, const std::optional<PathArg>& workcell) {
    return to_python(to_json(check_program({path_text(path, "path"), path_text(workcell, "workcell")})));
}

}  // namespace
}  // namespace asmplan

PYBIND11_MODULE(_asmplan, m) {
    using namespace asmplan;
    m.doc() = "asmplan: robotic assembly planning — tools, sequences, robot programs (docs/python.md)";
    m.attr("__version__") = asmplan_version();
    // Whether this build reads STEP files (cmake -DASMPLAN_WITH_CAD); import_cad raises ValueError without.
    m.attr("cad_available") = cad_import_available();
    // The package's __init__ points the data lookup at the rules and data a wheel carries.
    m.def(
        "_set_share_dir", [](const PathArg& dir) { set_share_dir(path_text(dir, "dir")); }, py::arg("dir"));
    m.def("data_dir", &default_data_dir, "where the bundled products, robots, workcells and catalogue are read from");
    m.def("rules_dir", &default_rules_dir, "where the CLIPS rules are read from");

    // The same classes as the C++ errors, under one asmplan.Error, each also the built-in a
    // Python user catches: an input error is a ValueError (an IoError also an OSError), a plan
    // that cannot be made a RuntimeError, an argument of the wrong type a TypeError (raised by
    // the package's __init__ from pybind11's overload error). Messages are the command line's.
    const auto error_class = [&m](const char* name, const py::tuple& bases, const char* doc) {
        PyObject* cls = PyErr_NewExceptionWithDoc((std::string("asmplan.") + name).c_str(), doc, bases.ptr(), nullptr);
        if (!cls) throw py::error_already_set();
        m.attr(name) = py::handle(cls);
        return cls;  // kept for the module's life, as pybind11's own exception types are
    };
    static PyObject* error = error_class("Error", py::make_tuple(py::handle(PyExc_Exception)), "Every error asmplan raises.");
    static PyObject* input_error = error_class("InputError", py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)),
                                               "Bad input: a file, a field or a value; the message names it.");
    static PyObject* parse_error =
        error_class("ParseError", py::make_tuple(py::handle(input_error)), "A file that could not be parsed.");
    static PyObject* validation_error = error_class("ValidationError", py::make_tuple(py::handle(input_error)),
                                                    "A file that parsed but breaks a rule of the model.");
    static PyObject* io_error = error_class("IoError", py::make_tuple(py::handle(input_error), py::handle(PyExc_OSError)),
                                            "A file that could not be read or written.");
    static PyObject* usage_error =
        error_class("UsageError", py::make_tuple(py::handle(input_error)), "An argument out of range or not one of its choices.");
    static PyObject* no_plan = error_class("NoPlan", py::make_tuple(py::handle(error), py::handle(PyExc_RuntimeError)),
                                           "No plan can be made; the message says why.");
    error_class("ArgumentTypeError", py::make_tuple(py::handle(error), py::handle(PyExc_TypeError)),
                "An argument of the wrong type; the message names it.");
    // pybind11's translator type takes the pointer by value.
    py::register_exception_translator([](std::exception_ptr thrown) {  // NOLINT(performance-unnecessary-value-param)
        try {
            if (thrown) std::rethrow_exception(thrown);
        } catch (const ParseError& e) {
            PyErr_SetString(parse_error, e.what());
        } catch (const ValidationError& e) {
            PyErr_SetString(validation_error, e.what());
        } catch (const IoError& e) {
            PyErr_SetString(io_error, e.what());
        } catch (const RequestError& e) {
            PyErr_SetString(usage_error, e.message().render(keyword_spelling).c_str());
        } catch (const UsageError& e) {
            PyErr_SetString(usage_error, e.what());
        } catch (const InputError& e) {
            PyErr_SetString(input_error, e.what());
        } catch (const NoPlan& e) {
            PyErr_SetString(no_plan, e.message.empty() ? e.what() : e.message.render(keyword_spelling).c_str());
        }
    });

    py::class_<PyProduct>(m, "Product", "A product: its parts, constraints and tools, compiled for planning")
        .def_property_readonly("name", [](const PyProduct& p) { return p.product.name; })
        .def_property_readonly("source", [](const PyProduct& p) { return p.product.source; })
        .def_property_readonly("size", [](const PyProduct& p) { return p.product.size(); })
        .def_property_readonly("part_names",
                               [](const PyProduct& p) -> std::vector<std::string> {
                                   std::vector<std::string> names;
                                   for (const Part& part : p.product.parts) names.push_back(part.name);
                                   return names;
                               })
        .def_property_readonly("is_shell", [](const PyProduct& p) { return p.problem->is_shell(); })
        .def(
            "to_dict", [](const PyProduct& p) { return to_python(product_document(p.product)); }, "the product file as a dict")
        .def(
            "write", [](const PyProduct& p, const PathArg& path) { write_product(path_text(path, "path"), p.product); },
            py::arg("path"))
        .def("__len__", [](const PyProduct& p) { return p.product.size(); })
        .def("__repr__", [](const PyProduct& p) {
            return fmt::format("<asmplan.Product '{}', {} parts>", p.product.name, p.product.size());
        });

    py::class_<PyPlan>(m, "Plan", "A finished plan: tools, sequence, task plan, robot programs, cycle time")
        .def_property_readonly("sequence", [](const PyPlan& p) { return ids_from_sequence(p.result.solve.result.best); })
        .def_property_readonly("status", [](const PyPlan& p) { return std::string(to_string(p.result.solve.result.status)); })
        .def_property_readonly("cycle_time", [](const PyPlan& p) { return p.result.execution.cycle.total; })
        .def_property_readonly("product", [](const PyPlan& p) { return PyProduct(p.result.product); })
        .def_property_readonly("programs", &PyPlan::programs, "program files by name")
        .def("to_dict", &PyPlan::to_dict, "the same keys as `asmplan plan --json`")
        .def("write_programs", &PyPlan::write_programs, py::arg("directory"), "writes the program files; returns their paths")
        .def("report_html", &PyPlan::report_html)
        .def("write_report", &PyPlan::write_report, py::arg("path"));

    // The docstrings (python/docstrings.hpp), kept for the module's lifetime.
    static const std::string solve_doc = python_docs::solve(), plan_doc = python_docs::plan(),
                             compare_doc = python_docs::compare(), select_doc = python_docs::select_tools(),
                             report_doc = python_docs::report(), pareto_doc = python_docs::pareto(),
                             load_doc = python_docs::load_product(), cad_doc = python_docs::import_cad(),
                             arrays_doc = python_docs::product_from_arrays(), check_doc = python_docs::check(),
                             evaluate_doc = python_docs::evaluate(), program_doc = python_docs::check_program();
    m.def("load_product", &load_product, py::arg("path"), load_doc.c_str());
    const CadImportRequest cad_defaults;
    m.def("import_cad", &import_cad_file, py::arg("path"), py::arg("tolerance") = cad_defaults.options.tolerance,
          py::arg("base") = "", py::arg("density") = cad_defaults.options.default_density,
          py::arg("threads") = cad_defaults.options.threads, py::arg("subassemblies") = cad_defaults.subassemblies,
          py::arg("unit") = cad_defaults.unit, py::arg("up") = cad_defaults.up,
          py::arg("overlap_tolerance") = cad_defaults.options.overlap_tolerance, py::arg("codepage") = cad_defaults.codepage,
          cad_doc.c_str());
    m.def("load_product_from_db", &load_product_from_db, py::arg("db"), py::arg("name"), "a product from an asmplan database");
    m.def("product_from_dict", &product_from_dict, py::arg("document"), py::arg("source") = "<dict>",
          py::arg("base_dir") = PathArg{"."}, "a product from a dict in the product file format");
    m.def("product_from_arrays", &product_from_arrays, py::arg("name"), py::arg("precedence"), py::arg("tools") = py::none(),
          py::arg("directions") = py::none(), py::arg("names") = py::none(), py::arg("base") = py::none(),
          py::arg("stability") = py::none(), py::arg("interference") = py::none(), py::arg("contact") = py::none(),
          py::arg("transition_cost") = py::none(), arrays_doc.c_str());
    m.def("check", &check, py::arg("product"), check_doc.c_str());
    m.def("evaluate", &py_evaluate, py::arg("product"), py::arg("sequence"), py::arg("objectives") = std::vector<std::string>{},
          evaluate_doc.c_str());
    // The defaults are the request's own (planning/planner.hpp, planning/defaults.hpp).
    const SolveRequest solve_defaults;
    const CompareConfig compare_defaults;
    m.def("solve", &py_solve, py::arg("product"), py::arg("algorithm") = solve_defaults.algorithm,
          py::arg("objective") = solve_defaults.objective, py::arg("seed") = solve_defaults.options.seed,
          py::arg("params") = std::map<std::string, py::object>{}, py::arg("preset") = "", py::arg("time_limit") = 0.0,
          py::arg("max_evaluations") = 0, py::arg("max_iterations") = 0, py::arg("list") = 0,
          py::arg("best") = solve_defaults.options.best_count, py::arg("threads") = solve_defaults.options.threads,
          py::arg("history") = true, py::arg("progress") = py::none(), solve_doc.c_str());
    m.def("compare", &py_compare, py::arg("product"), py::arg("algorithms") = compare_default_algorithms,
          py::arg("objective") = solve_defaults.objective, py::arg("runs") = compare_defaults.runs,
          py::arg("seed") = compare_defaults.base_seed, py::arg("threads") = compare_defaults.threads,
          py::arg("params") = py::dict(), py::arg("preset") = "", py::arg("time_limit") = 0.0, py::arg("max_evaluations") = 0,
          py::arg("history") = false, py::arg("progress") = py::none(), compare_doc.c_str());
    m.def("select_tools", &select_tools_for, py::arg("product"), py::arg("catalogue") = py::none(), py::arg("mu") = default_mu(),
          py::arg("allow_unassigned") = false, py::arg("rules") = py::none(), select_doc.c_str());
    m.def("plan", &py_plan, py::arg("product"), py::arg("algorithm") = solve_defaults.algorithm,
          py::arg("objective") = solve_defaults.objective, py::arg("seed") = solve_defaults.options.seed,
          py::arg("select_tools") = false, py::arg("catalogue") = py::none(), py::arg("mu") = default_mu(),
          py::arg("allow_unassigned") = false, py::arg("workcell") = py::none(), py::arg("dialect") = "", py::arg("date") = "",
          py::arg("best") = solve_defaults.options.best_count, py::arg("threads") = solve_defaults.options.threads,
          py::arg("check_collisions") = false, py::arg("motion_seed") = default_motion_seed, plan_doc.c_str());
    m.def("report", &py_report, py::arg("product"), py::arg("sequence") = py::none(), py::arg("objective") = "",
          py::arg("workcell") = py::none(), py::arg("comparison") = py::none(), py::arg("pareto") = "", report_doc.c_str());
    m.def("pareto", &py_pareto, py::arg("product"), py::arg("criteria"), py::arg("algorithm") = "auto", py::arg("seed") = 1,
          py::arg("params") = std::map<std::string, py::object>{}, py::arg("time_limit") = 0.0, py::arg("max_evaluations") = 0,
          py::arg("workcell") = py::none(), pareto_doc.c_str());
    m.def("check_program", &py_check_program, py::arg("path"), py::arg("workcell") = py::none(), program_doc.c_str());
    m.def("algorithms", []() -> std::vector<std::string> {
        std::vector<std::string> ids;
        for (const auto& info : algorithms()) ids.push_back(info.id);
        return ids;
    });
    m.def("objectives", []() -> std::vector<std::string> {
        std::vector<std::string> ids;
        for (const auto& p : objective_presets()) ids.push_back(p.id);
        return ids;
    });
}
