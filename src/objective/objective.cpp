// SPDX-License-Identifier: Apache-2.0
#include "objective/objective.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "util/errors.hpp"
#include "util/suggest.hpp"

namespace asmplan {

namespace {

constexpr double max_objective_weight = 1e6;

std::string excerpt_number(const std::string& text) { return text.size() > 40 ? text.substr(0, 40) + "..." : text; }

struct Spec {
    std::string name;
    std::map<std::string, std::string> values;
};

Spec parse_spec(const std::string& text) {
    Spec spec;
    const auto colon = text.find(':');
    spec.name = text.substr(0, colon);
    if (colon == std::string::npos) return spec;
    std::stringstream rest(text.substr(colon + 1));
    std::string item;
    while (std::getline(rest, item, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw UsageError(fmt::format("objective '{}': '{}' is not key=value", text, item));
        spec.values[item.substr(0, eq)] = item.substr(eq + 1);
    }
    return spec;
}

double to_number(const std::string& objective, const std::string& key, const std::string& text) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument(text);
        return v;
    } catch (const std::exception&) {
        throw UsageError(fmt::format("objective '{}': parameter '{}' must be a number; got '{}'", objective, key, text));
    }
}

std::map<std::string, double> resolve(const ObjectivePreset& preset, const Spec& spec) {
    std::map<std::string, double> values;
    for (const auto& p : preset.params) values[p.name] = p.default_value;
    for (const auto& [key, text] : spec.values) {
        if (!values.count(key)) {
            std::string known;
            for (const auto& p : preset.params) known += (known.empty() ? "" : ", ") + p.name;
            throw UsageError(fmt::format("objective '{}' has no parameter '{}' (parameters: {})", preset.id, key,
                                         known.empty() ? "none" : known));
        }
        values[key] = to_number(preset.id, key, text);
        // Beyond 1e6 a weight makes the costs of long sequences overflow; no objective needs it.
        if (values[key] < 0 || values[key] > max_objective_weight)
            throw UsageError(fmt::format("objective '{}': parameter '{}' must lie in [0, {:g}]; got {}", preset.id, key,
                                         max_objective_weight, excerpt_number(text)));
    }
    return values;
}

struct LexKey {
    std::vector<std::string> metrics;
    bool maximise = false;
};

int metric_count(const Metrics& m, const std::string& name) {
    if (name == "direction_changes") return m.direction_changes;
    if (name == "tool_changes") return m.tool_changes;
    if (name == "operation_changes") return m.operation_changes;
    if (name == "stability_index") return m.stability_index;
    if (name == "base_first") return m.base_first;
    if (name == "separations") return m.separations;
    return 0;
}

Objective build_lexicographic(const ObjectiveArguments& a) {
    const Problem& pb = a.problem;
    const std::string& text = a.spec;
    std::string order = "direction_changes+tool_changes>-stability_index";
    for (const auto& [key, value] : a.text) {
        if (key != "order")
            throw UsageError(fmt::format("objective 'lexicographic' has no parameter '{}' (parameters: order)", key));
        order = value;
    }
    std::vector<LexKey> keys;
    std::stringstream in(order);
    std::string item;
    while (std::getline(in, item, '>')) {
        LexKey key;
        if (!item.empty() && item[0] == '-') {
            key.maximise = true;
            item = item.substr(1);
        }
        std::stringstream sum(item);
        std::string metric;
        while (std::getline(sum, metric, '+')) {
            static const std::vector<std::string> known{"direction_changes", "tool_changes", "operation_changes",
                                                        "stability_index", "base_first", "separations"};
            if (std::find(known.begin(), known.end(), metric) == known.end())
                throw UsageError(fmt::format("objective 'lexicographic': unknown metric '{}' in order (metrics: "
                                             "direction_changes, tool_changes, operation_changes, "
                                             "stability_index, base_first, separations)",
                                             metric));
            key.metrics.push_back(metric);
        }
        if (key.metrics.empty()) throw UsageError(fmt::format("objective 'lexicographic': empty key in order '{}'", order));
        keys.push_back(key);
    }
    const double n1 = std::max(1, pb.n - 1);
    auto range = [&](const std::string& metric) {
        if (metric == "stability_index") return pb.max_stability * n1;
        if (metric == "base_first") return 1.0;
        return n1;
    };
    // Each key outweighs everything after it: w_i = 1 + sum_{j>i} w_j * range_j.
    std::vector<double> w(keys.size(), 1.0);
    double tail = 0;
    for (std::size_t i = keys.size(); i-- > 0;) {
        w[i] = 1 + tail;
        double r = 0;
        for (const auto& metric : keys[i].metrics) r += range(metric);
        tail += w[i] * r;
    }
    const double violation_weight = 1 + tail;
    Objective o;
    o.id = "lexicographic";
    o.spec = text;
    o.formula = "lexicographic: violations > " + order;
    o.sense = Sense::Minimize;
    LinearWeights lw;
    for (std::size_t i = 0; i < keys.size(); ++i)
        for (const auto& metric : keys[i].metrics) {
            const double s = keys[i].maximise ? -w[i] : w[i];
            if (metric == "direction_changes") lw.direction += s;
            else if (metric == "tool_changes") lw.tool += s;
            else if (metric == "operation_changes") lw.operation += s;
            else if (metric == "stability_index") lw.stability -= s;
            else if (metric == "base_first") lw.base_first -= s;
            else if (metric == "separations") lw.separation += s;
        }
    if (lw.direction < 0 || lw.tool < 0 || lw.operation < 0 || lw.stability < 0 || lw.base_first < 0 ||
        lw.separation < 0)
        throw UsageError("objective 'lexicographic': changes and separations can only be minimised, stability "
                         "and base_first only maximised ('-' prefix)");
    o.weights = lw;
    o.value = [keys, w, violation_weight](const Metrics& m) {
        double v = violation_weight * m.violations;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            int sum = 0;
            for (const auto& metric : keys[i].metrics) sum += metric_count(m, metric);
            v += (keys[i].maximise ? -w[i] : w[i]) * sum;
        }
        return v;
    };
    return o;
}

Objective build_mishra_deb(const ObjectiveArguments& a) {
    const auto& v = a.values;
    const double n = a.problem.n, n1 = std::max(1.0, n - 1);
    const double w1 = v.at("w1"), w2 = v.at("w2"), w3 = v.at("w3"), w4 = v.at("w4");
    Objective o;
    o.sense = Sense::Maximize;
    o.formula = fmt::format("FF = {}(n-1-n_d)/(n-1) + {}(n-1-n_t)/(n-1) + {} B + {} SI/(2n-2) + 1/(FV/n+1)", w1, w2, w3, w4);
    o.value = [=](const Metrics& m) {
        return w1 * (n1 - m.direction_changes) / n1 + w2 * (n1 - m.tool_changes) / n1 + w3 * m.base_first +
               w4 * m.stability_index / (2 * n1) + 1.0 / (m.violations / n + 1.0);
    };
    o.weights.direction = w1 / n1;
    o.weights.tool = w2 / n1;
    o.weights.base_first = w3;
    o.weights.stability = w4 / (2 * n1);
    return o;
}

Objective build_murali(const ObjectiveArguments& a) {
    const double w = a.values.at("w"), n = a.problem.n;
    if (w > 1) throw UsageError(fmt::format("objective 'murali': w must lie in [0, 1]; got {}", w));
    Objective o;
    o.formula = fmt::format("f = {} n_d + {} n_t (+ n FV)", w, 1 - w);
    o.value = [=](const Metrics& m) { return w * m.direction_changes + (1 - w) * m.tool_changes + n * m.violations; };
    o.weights.direction = w;
    o.weights.tool = 1 - w;
    return o;
}

Objective build_lakshman(const ObjectiveArguments&) {
    Objective o;
    o.formula = "0.0005 (n_t + n_d) if feasible else 0.01 FV";
    o.value = [](const Metrics& m) {
        return m.feasible ? 0.0005 * (m.tool_changes + m.direction_changes) : 0.01 * m.violations;
    };
    o.weights.direction = o.weights.tool = 0.0005;
    return o;
}

Objective build_song(const ObjectiveArguments& a) {
    const double w1 = a.values.at("w1"), w2 = a.values.at("w2"), n = a.problem.n;
    Objective o;
    o.formula = fmt::format("S = {} D + {} G + 1 (+ n FV)", w1, w2);
    o.value = [=](const Metrics& m) { return w1 * m.direction_changes + w2 * m.separations + 1 + n * m.violations; };
    o.weights.direction = w1;
    o.weights.separation = w2;
    return o;
}

Objective build_shan(const ObjectiveArguments& a) {
    const double kt = a.values.at("k_t"), kd = a.values.at("k_d"), kl = a.values.at("k_l"), n = a.problem.n;
    Objective o;
    o.formula = fmt::format("E = (2.5 - N_p/N)^g (2N + {} n_t + {} n_d + {} n_l)", kt, kd, kl);
    o.value = [=](const Metrics& m) {
        const double g = m.feasible ? 1.0 : -1.0;
        return std::pow(2.5 - m.feasible_prefix / n, g) *
               (2 * n + kt * m.tool_changes + kd * m.direction_changes + kl * m.operation_changes);
    };
    o.weights.tool = kt;
    o.weights.direction = kd;
    o.weights.operation = kl;
    return o;
}

Objective build_weighted(const ObjectiveArguments& a) {
    const auto& v = a.values;
    LinearWeights lw;
    lw.direction = v.at("direction");
    lw.tool = v.at("tool");
    lw.operation = v.at("operation");
    lw.stability = v.at("stability");
    lw.transition = v.at("transition");
    lw.separation = v.at("separation");
    const double base = v.at("base"), violation = v.at("violation");
    lw.base_first = base;
    Objective o;
    o.formula = fmt::format("{} n_d + {} n_t + {} n_l - {} SI + {} (1-B) + {} travel + {} G + {} FV", lw.direction, lw.tool,
                            lw.operation, lw.stability, base, lw.transition, lw.separation, violation);
    o.weights = lw;
    o.value = [=](const Metrics& m) { return lw.of(m) + base + violation * m.violations; };
    return o;
}

}  // namespace

const std::vector<ObjectivePreset>& objective_presets() {
    static const std::vector<ObjectivePreset> presets{
        {"mishra-deb", "Mishra and Deb 2017 eq. 3 (maximise)",
         "FF = w1(n-1-n_d)/(n-1) + w2(n-1-n_t)/(n-1) + w3 B + w4 SI/(2n-2) + 1/(FV/n+1)",
         {{"w1", 0.25, "weight of direction changes"},
          {"w2", 0.25, "weight of tool changes"},
          {"w3", 0.1, "weight of the base part coming first"},
          {"w4", 0.4, "weight of the stability index"}},
         build_mishra_deb},
        {"murali", "Murali et al. 2018 eq. 1-3 (minimise)",
         "f = w n_d + (1-w) n_t, plus n*FV so that no infeasible sequence ranks before a feasible one",
         {{"w", 0.5, "weight of direction changes (1 gives eq. 3: directions only)"}},
         build_murali},
        {"lakshman", "Lakshman and Yatindra 2017 GA fitness (minimise)",
         "0.0005 (n_t + n_d) when feasible, else 0.01 FV (as in the paper's code)",
         {},
         build_lakshman},
        {"song", "Song et al. 2014 eq. 5 (minimise)",
         "S = w1 D + w2 G + 1 with D direction changes and G subassembly separations, plus n*FV",
         {{"w1", 1.0, "weight of redirections D"}, {"w2", 1.0, "weight of separations G"}},
         build_song},
        {"shan", "Shan et al. 2006 eq. 1 (minimise)",
         "E = (2.5 - N_p/N)^g (2N + k_t n_t + k_d n_d + k_l n_l), g = 1 if feasible else -1",
         {{"k_t", 1.0, "weight of tool changes"},
          {"k_d", 1.0, "weight of direction changes"},
          {"k_l", 1.0, "weight of operation-type changes"}},
         build_shan},
        {"weighted", "beyond the papers (minimise)",
         "direction n_d + tool n_t + operation n_l - stability SI + base (1-B) + transition travel "
         "+ separation G + violation FV",
         {{"direction", 1.0, "per direction change"},
          {"tool", 1.0, "per tool change"},
          {"operation", 0.0, "per operation-type change"},
          {"stability", 0.0, "per unit of stability index (subtracted)"},
          {"base", 0.0, "when the base part is not first"},
          {"transition", 0.0, "per unit of transition cost (robot travel)"},
          {"separation", 0.0, "per subassembly separation"},
          {"violation", 100.0, "per feasibility violation"}},
         build_weighted},
        {"lexicographic", "beyond the papers (minimise)",
         "violations first, then the keys of order=KEY>KEY>... (default "
         "direction_changes+tool_changes>-stability_index)",
         {},
         build_lexicographic,
         false},
    };
    return presets;
}


Objective make_objective(const std::string& text, const Problem& pb) {
    const Spec spec = parse_spec(text);
    const ObjectivePreset* preset = nullptr;
    for (const auto& p : objective_presets())
        if (p.id == spec.name) preset = &p;
    if (!preset) {
        std::string known;
        std::vector<std::string> names;
        for (const auto& p : objective_presets()) {
            known += (known.empty() ? "" : ", ") + p.id;
            names.push_back(p.id);
        }
        throw UsageError(
            fmt::format("unknown objective '{}'{} (objectives: {})", spec.name, did_you_mean(spec.name, names), known));
    }
    ObjectiveArguments args{*preset, text, preset->numeric_params ? resolve(*preset, spec) : std::map<std::string, double>{},
                            spec.values, pb};
    Objective o = preset->build(args);
    o.id = preset->id;
    o.spec = text;
    return o;
}

}  // namespace asmplan
