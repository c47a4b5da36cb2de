// SPDX-License-Identifier: Apache-2.0
#include "taskplan/task_plan.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "kbs/clips_engine.hpp"
#include "kbs/resource_selection.hpp"
#include "util/data_paths.hpp"
#include "util/text_table.hpp"

namespace asmplan {

int TaskPlan::count(const std::string& type) const {
    return static_cast<int>(std::count_if(tasks.begin(), tasks.end(), [&](const Task& t) { return t.type == type; }));
}

namespace {

std::string operation_symbol(const std::string& op) {
    std::string s;
    for (char c : op) s += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '_';
    return s.empty() ? "insert" : s;
}

}  // namespace

TaskPlan plan_tasks(const Problem& pb, const std::vector<int>& sequence, const Metrics& m, const Workcell& cell,
                    const std::string& rules_path) {
    ClipsEngine engine;
    engine.load_file(rules_path.empty() ? default_rules_dir() + "/task-planning.clp" : rules_path);
    engine.reset();
    // A part without tool data keeps whatever tool the robot holds: give it its neighbour's.
    std::vector<std::string> tools(sequence.size());
    for (std::size_t k = 0; k < sequence.size(); ++k)
        if (m.steps[k].tool >= 0) tools[k] = pb.tool_names[static_cast<std::size_t>(m.steps[k].tool)];
    for (std::size_t k = 1; k < tools.size(); ++k)
        if (tools[k].empty()) tools[k] = tools[k - 1];
    for (std::size_t k = tools.size(); k-- > 1;)
        if (tools[k - 1].empty()) tools[k - 1] = tools[k];
    for (auto& t : tools)
        if (t.empty()) t = "gripper";
    engine.assert_fact(fmt::format("(cell (rotating-fixture {}) (steps {}))", cell.rotating_fixture ? "yes" : "no", sequence.size()));
    engine.assert_fact("(robot-state)");
    engine.assert_fact("(cursor (step 1) (phase start))");
    for (std::size_t k = 0; k < sequence.size(); ++k) {
        const auto index = static_cast<std::size_t>(sequence[k]);
        const Part& part = pb.product->parts[index];
        const bool radial = pb.is_shell() && pb.shell_role[index] == ShellRole::Radial;
        engine.assert_fact(fmt::format(
            "(plan-step (index {}) (part {}) (name {}) (kind {}) (base {}) (tool {}) (direction {}) (operation {}) (count {}) "
            "(holder {}) (via {}))",
            k + 1, part.id, ClipsEngine::quote(part.name), part.type == PartType::Fastener ? "fastener" : "functional",
            part.base || k == 0 ? "yes" : "no", ClipsEngine::quote(tools[k]), to_string(m.steps[k].direction),
            operation_symbol(part.operation), part.count, cell.is_gripper(tools[k]) ? "gripper" : "tool",
            radial ? std::string(to_string(pb.product->shell->radial_direction)) : std::string("none")));
    }
    engine.run();
    TaskPlan plan;
    plan.product = pb.product->name;
    plan.sequence = ids_from_sequence(sequence);
    for (const Part& part : pb.product->parts)
        if (!part.mounting.empty()) plan.mounting[part.id] = part.mounting;
    for (const auto& f :
         engine.facts("task", {"n", "step", "type", "part", "target", "tool", "from", "direction", "via", "repeat", "item"})) {
        Task t;
        t.n = static_cast<int>(f.at("n").number);
        t.step = static_cast<int>(f.at("step").number);
        t.type = f.at("type").text;
        t.part = static_cast<int>(f.at("part").number);
        t.target = f.at("target").text;
        t.tool = f.at("tool").text;
        t.from = f.at("from").text;
        t.direction = f.at("direction").text == "none" ? "" : f.at("direction").text;
        t.via = f.at("via").text == "none" ? "" : f.at("via").text;
        t.repeat = static_cast<int>(f.at("repeat").number);
        t.item = static_cast<int>(f.at("item").number);
        plan.tasks.push_back(std::move(t));
    }
    std::sort(plan.tasks.begin(), plan.tasks.end(), [](const Task& a, const Task& b) { return a.n < b.n; });
    if (plan.tasks.empty() || plan.count("init") != static_cast<int>(sequence.size()))
        throw RuleError(fmt::format("the task-planning rules left steps without tasks ({} of {} planned)", plan.count("init"),
                                    sequence.size()));
    return plan;
}

nlohmann::json task_plan_to_json(const TaskPlan& plan) {
    nlohmann::json tasks = nlohmann::json::array();
    for (const Task& t : plan.tasks) {
        nlohmann::json j{{"n", t.n}, {"step", t.step}, {"type", t.type}};
        if (t.part) j["part"] = t.part;
        if (!t.target.empty()) j["target"] = t.target;
        if (!t.tool.empty()) j["tool"] = t.tool;
        if (!t.from.empty()) j["from"] = t.from;
        if (!t.direction.empty()) j["direction"] = t.direction;
        if (!t.via.empty()) j["via"] = t.via;
        if (t.repeat != 1) j["repeat"] = t.repeat;
        if (t.item) j["item"] = t.item;
        tasks.push_back(j);
    }
    return {{"product", plan.product}, {"sequence", plan.sequence}, {"tasks", tasks}};
}

std::string task_plan_table(const TaskPlan& plan) {
    TextTable t({"task", "step", "type", "part", "target", "detail"});
    for (const Task& task : plan.tasks) {
        std::string detail;
        if (!task.tool.empty()) detail = task.from.empty() ? task.tool : task.from + " -> " + task.tool;
        else if (task.type.rfind("reorient", 0) == 0) detail = task.from + " -> " + task.direction;
        else if (task.type == "move-to-side") detail = "to enter along " + task.via;
        else if (task.type == "enter-radially" || task.type == "leave-radially") detail = "along " + task.via;
        else if (!task.direction.empty()) detail = "along " + task.direction;
        if (task.repeat > 1) detail += fmt::format(" x{}", task.repeat);
        if (task.item) detail += fmt::format("{}item {}", detail.empty() ? "" : ", ", task.item);
        t.add({std::to_string(task.n), std::to_string(task.step), task.type, task.part ? std::to_string(task.part) : "",
               task.target, detail});
    }
    return t.render();
}

}  // namespace asmplan
