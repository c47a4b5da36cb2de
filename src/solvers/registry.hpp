// SPDX-License-Identifier: Apache-2.0
// The registry: the list of every solver's row (SolverInfo), each defined in the solver's own file.
// No self-registering statics: adding a solver is one line here (docs/adding-a-solver.md).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solvers/solver.hpp"

namespace asmplan {

const std::vector<SolverInfo>& solver_registry();

/// Throws UsageError listing the valid ids.
const SolverInfo& find_solver(const std::string& id);

/// What a run's thread count does: which solvers use more than one (SolverTraits::parallel).
std::string describe_solver_threads();

/// Every preset value names a declared parameter and lies in its range (the --param checks).
void validate_presets(const SolverInfo& info);

/// Defaults, then the preset, then --param values; every error names the parameter and value.
ParamValues resolve_params(const SolverInfo& info, const SolverOptions& options);

/// Runs the solver with a started copy of `stop`; the entry point the CLI and tests use.
SolveResult run_solver(const std::string& id, const Problem& problem, const Objective& objective,
                       StopCondition stop, const SolverOptions& options, Observer* observer = nullptr);

}  // namespace asmplan
