#include "solvers/registry.hpp"

#include <fmt/format.h>

#include <cmath>

#include "model/errors.hpp"
#include "solvers/exact.hpp"

namespace asmplan {

const std::vector<SolverInfo>& solver_registry() {
    static const std::vector<SolverInfo> table{
        {"exact", "Exact dynamic programme",
         "DP over feasible partial sequences: proven optimum, number of optimal and feasible sequences",
         "beyond the seeds (replaces the brute force of seeds/003 Appendix [2])",
         {true, true, false, true, true},
         {{"max_states", 2e7, 1, 1e10, true, "memory budget in DP states (about 64 bytes each)"}},
         {},
         [] { return std::make_unique<ExactSolver>(); }},
    };
    return table;
}

const SolverInfo& find_solver(const std::string& id) {
    for (const auto& info : solver_registry())
        if (info.id == id) return info;
    std::string ids;
    for (const auto& info : solver_registry()) ids += (ids.empty() ? "" : ", ") + info.id;
    throw UsageError(fmt::format("unknown algorithm '{}' (algorithms: {})", id, ids));
}

ParamValues resolve_params(const SolverInfo& info, const SolverOptions& options) {
    ParamValues values;
    for (const auto& p : info.params) values[p.name] = p.default_value;
    if (!options.preset.empty()) {
        const SolverPreset* preset = nullptr;
        for (const auto& p : info.presets)
            if (p.name == options.preset) preset = &p;
        if (!preset) {
            std::string names;
            for (const auto& p : info.presets) names += (names.empty() ? "" : ", ") + p.name;
            throw UsageError(fmt::format("algorithm '{}' has no preset '{}' (presets: {})", info.id, options.preset,
                                         names.empty() ? "none" : names));
        }
        for (const auto& [k, v] : preset->values) values[k] = v;
    }
    for (const auto& [key, text] : options.params) {
        const ParamSpec* spec = nullptr;
        for (const auto& p : info.params)
            if (p.name == key) spec = &p;
        if (!spec) {
            std::string names;
            for (const auto& p : info.params) names += (names.empty() ? "" : ", ") + p.name;
            throw UsageError(fmt::format("algorithm '{}' has no parameter '{}' (parameters: {})", info.id, key,
                                         names.empty() ? "none" : names));
        }
        double v = 0;
        try {
            std::size_t used = 0;
            v = std::stod(text, &used);
            if (used != text.size()) throw std::invalid_argument(text);
        } catch (const std::exception&) {
            throw UsageError(fmt::format("`{}.{}` must be a number; got '{}'", info.id, key, text));
        }
        if (spec->integer && std::floor(v) != v)
            throw UsageError(fmt::format("`{}.{}` must be an integer; got {}", info.id, key, text));
        if (v < spec->min || v > spec->max)
            throw UsageError(fmt::format("`{}.{}` must lie in [{}, {}]; got {}", info.id, key, spec->min, spec->max, text));
        values[key] = v;
    }
    return values;
}

SolveResult run_solver(const std::string& id, const Problem& problem, const Objective& objective, StopCondition stop,
                       const SolverOptions& options, Observer* observer) {
    const SolverInfo& info = find_solver(id);
    const ParamValues params = resolve_params(info, options);
    stop.start();
    const auto solver = info.factory();
    SolveResult result = solver->solve(problem, objective, stop, options, params, observer);
    result.seed = options.seed;
    return result;
}

}  // namespace asmplan
