// SPDX-License-Identifier: Apache-2.0
// Objectives: the fitness functions of the papers as presets, a weighted sum and a
// lexicographic order, all evaluated on Metrics.
//
// Every objective also states how it orders *feasible* sequences as a linear cost over the
// step terms (LinearWeights). That is what the exact solver minimises, so it is exact for every
// objective here: on feasible sequences each one is a monotone function of such a sum.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "constraints/problem.hpp"
#include "objective/metrics.hpp"

namespace asmplan {

enum class Sense { Minimize, Maximize };

// cost = direction*n_d + tool*n_t + operation*n_l - stability*SI - base_first*B
//        + transition*travel + separation*G, over feasible sequences. Weights are >= 0.
struct LinearWeights {
    double direction = 0, tool = 0, operation = 0, stability = 0, base_first = 0, transition = 0,
           separation = 0;
    double of(const Metrics& m) const {
        return direction * m.direction_changes + tool * m.tool_changes + operation * m.operation_changes -
               stability * m.stability_index - base_first * m.base_first + transition * m.travel +
               separation * m.separations;
    }
};

struct Objective {
    std::string id;           // preset id, e.g. "mishra-deb"
    std::string spec;         // the full spec it was built from, e.g. "murali:w=0.5"
    std::string formula;      // human-readable formula with the parameter values
    Sense sense = Sense::Minimize;
    std::function<double(const Metrics&)> value;  // the paper's formula, on any sequence
    LinearWeights weights;                         // its order on feasible sequences

    // Always "smaller is better", for solvers.
    double cost(const Metrics& m) const { return sense == Sense::Minimize ? value(m) : -value(m); }
};

struct ObjectiveParam {
    std::string name;
    double default_value;
    std::string meaning;
};

struct ObjectivePreset;

// What a preset's builder receives: its numeric parameters resolved (defaults, then the user's
// values, each checked), the raw text of each given value, and the problem.
struct ObjectiveArguments {
    const ObjectivePreset& preset;
    std::string spec;
    std::map<std::string, double> values;
    std::map<std::string, std::string> text;
    const Problem& problem;
};

// One row per objective: what `asmplan objectives` lists and how the objective is built.
struct ObjectivePreset {
    std::string id;
    std::string reference;  // the paper and equation it follows
    std::string description;
    std::vector<ObjectiveParam> params;
    Objective (*build)(const ObjectiveArguments&) = nullptr;
    bool numeric_params = true;  // false: the builder reads its own text parameters (lexicographic)
};

const std::vector<ObjectivePreset>& objective_presets();

// Builds an objective from "NAME" or "NAME:key=value,key=value". `lexicographic` takes
// order=KEY>KEY>..., each KEY a metric or a sum of metrics with '+', prefixed with '-' to
// maximise it (e.g. "lexicographic:order=direction_changes+tool_changes>-stability_index").
// Throws UsageError naming the bad part.
Objective make_objective(const std::string& spec, const Problem& problem);

}  // namespace asmplan
