// The registry: one static table of every solver, its traits, parameters, presets and paper.
// No self-registering statics: adding a solver is one row here (docs/adding-a-solver.md).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solvers/solver.hpp"

namespace asmplan {

struct SolverTraits {
    bool exact = false;
    bool proves_optimality = false;
    bool stochastic = false;
    bool handles_interference = true;
    bool thread_safe = true;
};

struct SolverPreset {
    std::string name;  // "paper"
    std::map<std::string, double> values;
    std::string note;  // where the values come from
};

struct SolverInfo {
    std::string id;
    std::string name;
    std::string description;
    std::string reference;
    SolverTraits traits;
    std::vector<ParamSpec> params;
    std::vector<SolverPreset> presets;
    std::function<std::unique_ptr<Solver>()> factory;
};

const std::vector<SolverInfo>& solver_registry();

// Throws UsageError listing the valid ids.
const SolverInfo& find_solver(const std::string& id);

// Every preset value names a declared parameter and lies in its range (the --param checks).
void validate_presets(const SolverInfo& info);

// Defaults, then the preset, then --param values; every error names the parameter and value.
ParamValues resolve_params(const SolverInfo& info, const SolverOptions& options);

// Runs the solver with a started copy of `stop`; the entry point the CLI and tests use.
SolveResult run_solver(const std::string& id, const Problem& problem, const Objective& objective,
                       StopCondition stop, const SolverOptions& options, Observer* observer = nullptr);

}  // namespace asmplan
