// SPDX-License-Identifier: Apache-2.0
#include "solvers/registry.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "util/errors.hpp"
#include "solvers/ant_colony.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/cuckoo_search.hpp"
#include "solvers/exact.hpp"
#include "solvers/genetic_algorithm.hpp"
#include "solvers/genetic_simulated_annealing.hpp"
#include "solvers/harmony_search.hpp"
#include "solvers/improved_cuckoo_search.hpp"
#include "solvers/particle_swarm.hpp"
#include "solvers/iterated_local_search.hpp"
#include "solvers/random_search.hpp"
#include "solvers/shell_ant_colony.hpp"
#include "solvers/simulated_annealing.hpp"
#include "util/suggest.hpp"

namespace asmplan {

namespace {

// A row is checked once, when the table is built: unique parameter names, defaults in range.
SolverInfo checked(SolverInfo info) {
    for (std::size_t i = 0; i < info.params.size(); ++i) {
        const ParamSpec& spec = info.params[i];
        for (std::size_t j = 0; j < i; ++j)
            if (info.params[j].name == spec.name)
                throw std::logic_error(fmt::format("solver '{}' declares parameter '{}' twice", info.id, spec.name));
        if (!(spec.default_value >= spec.min && spec.default_value <= spec.max))
            throw std::logic_error(fmt::format("solver '{}': the default of '{}' lies outside its range", info.id, spec.name));
    }
    return info;
}

}  // namespace

const std::vector<SolverInfo>& solver_registry() {
    static const std::vector<SolverInfo> table{
        checked(exact_info()),
        checked(branch_and_bound_info()),
        checked(genetic_algorithm_info()),
        checked(simulated_annealing_info()),
        checked(genetic_simulated_annealing_info()),
        checked(cuckoo_search_info()),
        checked(improved_cuckoo_search_info()),
        checked(ant_colony_info()),
        checked(shell_ant_colony_info()),
        checked(particle_swarm_info()),
        checked(harmony_search_info()),
        checked(random_search_info()),
        checked(iterated_local_search_info()),
    };
    return table;
}

const SolverInfo& find_solver(const std::string& id) {
    for (const auto& info : solver_registry())
        if (info.id == id) return info;
    std::string ids;
    std::vector<std::string> names;
    for (const auto& info : solver_registry()) {
        ids += (ids.empty() ? "" : ", ") + info.id;
        names.push_back(info.id);
    }
    throw UsageError(fmt::format("unknown algorithm '{}'{} (algorithms: {})", id, did_you_mean(id, names), ids));
}

std::string describe_solver_threads() {
    std::string ids;
    for (const auto& info : solver_registry())
        if (info.traits.parallel) ids += (ids.empty() ? "" : ", ") + info.id;
    return fmt::format(
        "threads for the algorithms that use them ({}; the others run on one); the result does not "
        "depend on the number",
        ids);
}

namespace {

const ParamSpec* find_param(const SolverInfo& info, const std::string& key) {
    for (const auto& p : info.params)
        if (p.name == key) return &p;
    return nullptr;
}

std::string param_names(const SolverInfo& info) {
    std::string names;
    for (const auto& p : info.params) names += (names.empty() ? "" : ", ") + p.name;
    return names.empty() ? "none" : names;
}

// The one check of a parameter value, for a preset's values as for --param.
void check_param(const SolverInfo& info, const ParamSpec& spec, double v, const std::string& text) {
    if (!std::isfinite(v)) throw UsageError(fmt::format("`{}.{}` must be a finite number; got {}", info.id, spec.name, text));
    if (spec.integer && std::floor(v) != v)
        throw UsageError(fmt::format("`{}.{}` must be an integer; got {}", info.id, spec.name, text));
    if (!(v >= spec.min && v <= spec.max))
        throw UsageError(fmt::format("`{}.{}` must lie in [{}, {}]; got {}", info.id, spec.name, spec.min, spec.max, text));
}

}  // namespace

void validate_presets(const SolverInfo& info) {
    for (const auto& preset : info.presets)
        for (const auto& [key, v] : preset.values) {
            const ParamSpec* spec = find_param(info, key);
            if (!spec)
                throw UsageError(fmt::format("algorithm '{}', preset '{}': no parameter '{}' (parameters: {})", info.id,
                                             preset.name, key, param_names(info)));
            check_param(info, *spec, v, fmt::format("{} (preset '{}')", v, preset.name));
        }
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
        validate_presets(info);
        for (const auto& [k, v] : preset->values) values[k] = v;
    }
    for (const auto& [key, text] : options.params) {
        const ParamSpec* spec = find_param(info, key);
        if (!spec)
            throw UsageError(fmt::format("algorithm '{}' has no parameter '{}' (parameters: {})", info.id, key, param_names(info)));
        double v = 0;
        try {
            std::size_t used = 0;
            v = std::stod(text, &used);
            if (used != text.size()) throw std::invalid_argument(text);
        } catch (const std::exception&) {
            throw UsageError(fmt::format("`{}.{}` must be a number; got '{}'", info.id, key, text));
        }
        check_param(info, *spec, v, text);
        values[key] = v;
    }
    return values;
}

SolveResult run_solver(const std::string& id, const Problem& problem, const Objective& objective, StopCondition stop,
                       const SolverOptions& options, Observer* observer) {
    const SolverInfo& info = find_solver(id);
    SolverSettings settings;
    settings.seed = options.seed;
    settings.max_solutions = options.max_solutions;
    if (options.best_count < 1 || options.best_count > max_best_count)
        throw UsageError(
            fmt::format("best: at most {} sequences can be ranked, at least 1; got {}", max_best_count, options.best_count));
    settings.best_count = options.best_count;
    if (options.threads < 1 || options.threads > max_threads)
        throw UsageError(fmt::format("threads: at least 1 and at most {}; got {}", max_threads, options.threads));
    settings.threads = options.threads;
    settings.params = resolve_params(info, options);
    stop.start();
    const auto solver = info.factory();
    SolveResult result = solver->solve(problem, objective, stop, settings, observer);
    result.seed = options.seed;
    return result;
}

}  // namespace asmplan
