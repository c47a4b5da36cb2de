// SPDX-License-Identifier: Apache-2.0
// The criteria of a Pareto front: the metrics an engineer trades against each other, each as a
// value to minimise (stability, which the papers maximise, enters negated).
#pragma once

#include <string>
#include <vector>

#include "objective/metrics.hpp"

namespace asmplan {

enum class Criterion { Direction, Tool, Operation, Stability, Travel, Cycle };

/// One row per criterion: its name on the command line and in the JSON, what it counts, and
/// whether it is a sum of step terms (the exact front's labels; the cycle time is not).
struct CriterionInfo {
    Criterion criterion;
    std::string name;
    std::string meaning;
    bool step_sum = true;
};

const std::vector<CriterionInfo>& criteria();
/// The names, comma-separated: what a help text lists.
std::string describe_criteria();
const CriterionInfo& criterion_info(Criterion c);

/// "direction,tool" -> the criteria, in order; two to four distinct names, each one of
/// criteria(). Throws UsageError naming the bad one.
std::vector<Criterion> parse_criteria(const std::string& text);

/// The value a front minimises, from the metrics of a feasible sequence (not Cycle: the
/// planning layer measures it in the cell).
double criterion_value(Criterion c, const Metrics& m);
/// The value as a user reads it: the stability index positive.
double shown_value(Criterion c, double minimised);

}  // namespace asmplan
