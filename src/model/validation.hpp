// SPDX-License-Identifier: Apache-2.0
// Structural validation of a product: sizes, ranges, ids, self-precedence and cycles.
// Whether a feasible sequence exists at all is decided in constraints/feasibility.hpp, which
// needs the compiled problem.
#pragma once

#include <string>
#include <vector>

#include "model/product.hpp"

namespace asmplan {

struct ValidationIssue {
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    std::string field;  ///< JSON path, e.g. "parts[3].directions[0]" or "precedence[2][2]"
    std::string message;
    /// An error that says the product cannot be assembled (a precedence cycle) rather than that
    /// the file is malformed: alone, it is "no feasible plan" (exit code 1), not bad input.
    bool infeasible = false;
};

struct ValidationReport {
    std::vector<ValidationIssue> issues;

    bool ok() const;
    void error(std::string field, std::string message);
    void infeasible(std::string field, std::string message);
    void warning(std::string field, std::string message);
    /// One line per issue: "FILE: FIELD: MESSAGE".
    std::string format(const std::string& source) const;
};

ValidationReport validate(const Product& product);

/// Throws ValidationError listing every error when the product is not valid; when its only
/// errors say it cannot be assembled, InfeasibleProduct (util/errors.hpp) with them.
void require_valid(const Product& product);

/// A cycle in the precedence relation as 1-based part ids, first == last; empty if acyclic.
std::vector<int> find_precedence_cycle(const IntMatrix& precedence);

}  // namespace asmplan
