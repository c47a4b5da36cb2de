// SPDX-License-Identifier: Apache-2.0
// The exact Pareto front: the forward DP of solvers/exact.cpp with a set of labels per state
// instead of one cost.
//
// A state is (assembled set, last part, direction run, tool run), as in the single-objective DP:
// every criterion that is a sum of step terms (direction, tool and operation changes, stability,
// travel) adds, from a state, a value that depends on the state and the next part only. So the
// values of a sequence's completions do not depend on how its prefix reached the state, and a
// prefix whose values another prefix of the same state matches or beats in every criterion can
// be dropped: its completions are matched or beaten too. Each state keeps the non-dominated value
// vectors of the prefixes that reach it (the label-setting method of multi-objective shortest
// paths, Martins 1984, here on the layered DAG of feasible prefixes), each label with a pointer
// to the label it extends, so every point of the final front is traced back to one sequence.
// The front is that of the last layer's labels, one sequence per distinct value vector.
//
// Dead ends are pruned as in the single-objective DP (greedy disassembly, constraints/
// disassembly.hpp). Budget: `max_labels` and the stop condition, checked while a layer is
// built; a stopped search has no front and says where it stopped.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "constraints/disassembly.hpp"
#include "objective/step_cost.hpp"
#include "solvers/pareto.hpp"
#include "util/errors.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec max_labels{.name = "max_labels",
                           .default_value = 2e7,
                           .min = 1,
                           .max = 1e10,
                           .integer = true,
                           .meaning = "labels kept at most (value vectors over all states)"};
}  // namespace parameters

constexpr std::size_t max_criteria = 4;
using Values = std::array<double, max_criteria>;

struct Label {
    Values values{};
    std::uint32_t from_state = 0;  // index of the state it extends in its set's list, layer k - 1
    std::uint32_t from_label = 0;
};

struct LabelledState {
    std::uint8_t last = 0;
    std::uint8_t dir_run = 0;
    std::uint64_t tool_run = 0;
    std::vector<Label> labels;
};

using Layer = std::unordered_map<PartMask, std::vector<LabelledState>>;

bool covers(const Values& a, const Values& b, std::size_t d) {
    for (std::size_t i = 0; i < d; ++i)
        if (a[i] > b[i]) return false;
    return true;
}

class FrontSearch {
public:
    FrontSearch(const Problem& pb, const std::vector<Criterion>& criteria, const StopCondition& stop, double max_labels)
        : pb_(pb), criteria_(criteria), d_(criteria.size()), stop_(stop), max_labels_(max_labels) {}

    bool run() {
        layers_.assign(static_cast<std::size_t>(pb_.n + 1), Layer{});
        for (int p = 0; p < pb_.n; ++p) {
            if (!pb_.insertion_directions(p, PartMask{0}) || !completable(layers_[1], bit_of(p))) continue;
            const StepOutcome s =
                step_after(pb_, LinearWeights{}, RunState{}, p, pb_.insertion_directions(p, PartMask{0}), PartMask{0});
            add(layers_[1], bit_of(p), static_cast<std::uint8_t>(p), s.after, Label{});
        }
        for (int k = 1; k < pb_.n; ++k) {
            Layer& next = layers_[static_cast<std::size_t>(k + 1)];
            for (const auto& [assembled, states] : layers_[static_cast<std::size_t>(k)]) {
                for (std::size_t si = 0; si < states.size(); ++si) {
                    const LabelledState& from = states[si];
                    for (int p = 0; p < pb_.n; ++p) {
                        if (assembled & bit_of(p)) continue;
                        const std::uint8_t dirs = pb_.insertion_directions(p, assembled);
                        if (!dirs || !completable(next, assembled | bit_of(p))) continue;
                        const StepOutcome s = step_after(pb_, LinearWeights{}, RunState{from.last, from.dir_run, from.tool_run},
                                                         p, dirs, assembled);
                        const Values step = step_values(from.last, p, s);
                        for (std::size_t li = 0; li < from.labels.size(); ++li) {
                            Label label{from.labels[li].values, static_cast<std::uint32_t>(si), static_cast<std::uint32_t>(li)};
                            for (std::size_t i = 0; i < d_; ++i) label.values[i] += step[i];
                            add(next, assembled | bit_of(p), static_cast<std::uint8_t>(p), s.after, label);
                        }
                        if ((++work_ & 1023) == 0 && (stop_.reached(0, 0, std::numeric_limits<double>::infinity()) ||
                                                      static_cast<double>(labels_) > max_labels_)) {
                            open_layer_ = k;
                            return false;
                        }
                    }
                }
            }
            dead_.clear();
            if (next.empty()) break;
        }
        return true;
    }

    // The front of the last layer, each point traced back to a sequence.
    std::vector<ParetoPoint> front() const {
        std::vector<ParetoPoint> points;
        for (const auto& [assembled, states] : layers_[static_cast<std::size_t>(pb_.n)])
            for (const LabelledState& s : states)
                for (const Label& label : s.labels)
                    points.push_back(ParetoPoint{{label.values.begin(), label.values.begin() + static_cast<std::ptrdiff_t>(d_)},
                                                 trace(s, label)});
        // Hash order is not the same on every library: sort the sequences first, so the one kept
        // for a value vector does not depend on it.
        std::sort(points.begin(), points.end(), [](const ParetoPoint& a, const ParetoPoint& b) {
            return std::tie(a.values, a.sequence) < std::tie(b.values, b.sequence);
        });
        return non_dominated(std::move(points));
    }

    std::uint64_t labels() const { return labels_; }
    int open_layer() const { return open_layer_; }

private:
    Values step_values(int last, int next, const StepOutcome& s) const {
        Values v{};
        const auto li = static_cast<std::size_t>(last), ni = static_cast<std::size_t>(next);
        for (std::size_t i = 0; i < d_; ++i) {
            switch (criteria_[i]) {
                case Criterion::Direction: v[i] = s.direction_change; break;
                case Criterion::Tool: v[i] = s.tool_change; break;
                case Criterion::Operation: v[i] = pb_.operation[li] != pb_.operation[ni]; break;
                case Criterion::Stability: v[i] = -pb_.stability[li][ni]; break;
                case Criterion::Travel: v[i] = pb_.transition[li][ni]; break;
                case Criterion::Cycle: break;  // refused before the search
            }
        }
        return v;
    }

    bool completable(const Layer& next, PartMask assembled) {
        if (!pb_.has_interference || next.count(assembled)) return true;
        if (dead_.count(assembled)) return false;
        if (can_complete(pb_, assembled)) return true;
        dead_.insert(assembled);
        return false;
    }

    // Adds `label` to the state (set, last, runs) unless a label there covers it; drops the
    // labels it dominates.
    void add(Layer& layer, PartMask assembled, std::uint8_t last, const RunState& run, const Label& label) {
        auto& states = layer[assembled];
        LabelledState* state = nullptr;
        for (LabelledState& s : states)
            if (s.last == last && s.dir_run == run.dir_run && s.tool_run == run.tool_run) {
                state = &s;
                break;
            }
        if (!state) {
            states.push_back(LabelledState{last, run.dir_run, run.tool_run, {}});
            state = &states.back();
        }
        auto& labels = state->labels;
        for (const Label& l : labels)
            if (covers(l.values, label.values, d_)) return;
        const std::size_t before = labels.size();
        labels.erase(
            std::remove_if(labels.begin(), labels.end(), [&](const Label& l) { return covers(label.values, l.values, d_); }),
            labels.end());
        labels_ -= before - labels.size();
        labels.push_back(label);
        ++labels_;
    }

    std::vector<int> trace(const LabelledState& end, const Label& label) const {
        std::vector<int> reversed;
        const LabelledState* state = &end;
        const Label* at = &label;
        PartMask assembled = pb_.narrow.all;
        for (int k = pb_.n; k >= 1; --k) {
            reversed.push_back(state->last);
            if (k == 1) break;
            assembled &= ~bit_of(state->last);
            const LabelledState& from = layers_[static_cast<std::size_t>(k - 1)].at(assembled)[at->from_state];
            at = &from.labels[at->from_label];
            state = &from;
        }
        return {reversed.rbegin(), reversed.rend()};
    }

    const Problem& pb_;
    const std::vector<Criterion>& criteria_;
    std::size_t d_;
    const StopCondition& stop_;
    double max_labels_;
    std::vector<Layer> layers_;
    std::unordered_set<PartMask> dead_;
    std::uint64_t labels_ = 0;
    std::uint64_t work_ = 0;
    int open_layer_ = -1;
};

ParetoResult exact_front(const Problem& pb, const StopCondition& stop, const ParetoSettings& settings) {
    if (pb.n > 64)
        throw UsageError(
            fmt::format("the exact front handles at most 64 parts (a state's set is one 64-bit word); this product "
                        "has {}: use nsga2",
                        pb.n));
    for (Criterion c : settings.criteria)
        if (!criterion_info(c).step_sum)
            throw UsageError(fmt::format("the exact front needs criteria that are sums of step terms; '{}' is not: use nsga2",
                                         criterion_info(c).name));
    FrontSearch search(pb, settings.criteria, stop, settings.params.at(parameters::max_labels.name));
    ParetoResult result;
    result.exact = true;
    result.complete = search.run();
    result.work = search.labels();
    if (result.complete) {
        result.front = search.front();
        if (result.front.empty()) result.message = "no feasible sequence";
    } else {
        result.message = fmt::format("stopped by the {} at layer {} of {} with {} labels: no front",
                                     static_cast<double>(search.labels()) > settings.params.at(parameters::max_labels.name)
                                         ? std::string_view("label budget")
                                         : stop.reason(0, 0, std::numeric_limits<double>::infinity()),
                                     search.open_layer(), pb.n, search.labels());
    }
    result.seconds = stop.elapsed();
    return result;
}

}  // namespace

ParetoAlgorithmInfo pareto_exact_info() {
    return {
        .id = "exact",
        .name = "Exact Pareto front",
        .reference = "label-setting DP over feasible partial sequences (Martins 1984, on asmplan's DP states); at most 64 parts",
        .exact = true,
        .params = {parameters::max_labels},
        .run = exact_front};
}

}  // namespace asmplan
