// SPDX-License-Identifier: Apache-2.0
// The collision check (collision/cell_world.hpp, collision/motion_check.hpp): poses of the
// punching machine's cell checked per second (its GP7, a gripper and five scene boxes), and the
// whole check of a punching machine program; the same poses with a part carried and parts in the
// fixture; a joint move planned around a box in its way
// (collision/joint_path_planner.hpp), and the whole program of the cell with a pillar between
// the rack and the fixture planned clear (collision/detours.hpp).
// Run: build/bench/asmplan_collision_bench
#include <benchmark/benchmark.h>

#include <random>

#include "collision/detours.hpp"
#include "collision/joint_path_planner.hpp"
#include "collision/motion_check.hpp"
#include "io/product_json.hpp"
#include "io/workcell_json.hpp"
#include "objective/metrics.hpp"
#include "solvers/operators.hpp"
#include "taskplan/task_plan.hpp"

namespace asmplan {
namespace {

Workcell punching_cell() { return read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/punching_machine.json"); }

// 1024 poses drawn within the arm's joint limits, the same every run.
std::vector<JointAngles> random_poses(const Workcell& cell) {
    std::mt19937 rng(1);
    std::vector<JointAngles> poses(1024);
    for (JointAngles& q : poses)
        for (std::size_t k = 0; k < q.size(); ++k)
            q[k] = std::uniform_real_distribution<double>(cell.arm->joints[k].lower_deg, cell.arm->joints[k].upper_deg)(rng);
    return poses;
}

// One pose: the arm's self-collision pairs, its capsules against the scene, the tool's three
// boxes against the scene and the arm (the pairs counted as "pairs").
void BM_CellPose(benchmark::State& state) {
    const Workcell cell = punching_cell();
    const CellWorld world(cell);
    const std::vector<JointAngles> poses = random_poses(cell);
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(world.contacts(poses[k++ % poses.size()], "2-finger parallel gripper"));
    }
    const double capsules = static_cast<double>(cell.arm->collision_capsules.size());
    const double pairs = capsules * capsules / 2 + capsules * static_cast<double>(cell.scene.size()) +
                         3.0 * (static_cast<double>(cell.scene.size()) + capsules);
    state.counters["poses/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * pairs, benchmark::Counter::kIsRate);
}

// The same poses with a part carried (a 60 x 40 x 30 mm box under the tool) and 16 parts in the
// fixture (20 mm cubes on a 4 x 4 grid 30 mm apart): each against the links, the carried one
// against the scene, the parked tools and the parts in the fixture too.
void BM_CellPoseWithParts(benchmark::State& state) {
    const Workcell cell = punching_cell();
    AssemblyShapes shapes;
    shapes.parts.emplace(1, box_shape({60, 40, 30}));
    MotionParts parts;
    parts.held = 1;
    parts.held_item = 1;
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) {
            const int id = 2 + 4 * row + column;
            shapes.parts.emplace(id, box_shape({20, 20, 20}));
            Frame3 at;
            at.p = {cell.fixture.x + 30.0 * column, cell.fixture.y + 30.0 * row, cell.fixture.z};
            parts.placed.push_back({id, 1, at});
        }
    const CellWorld world(cell, 2.5, &shapes);
    const std::vector<JointAngles> poses = random_poses(cell);
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(world.contacts(poses[k++ % poses.size()], "2-finger parallel gripper", {}, "", &parts));
    }
    state.counters["poses/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_CheckProgram(benchmark::State& state) {
    const Workcell cell = punching_cell();
    const Product product = read_product_file(std::string(ASMPLAN_DATA_DIR) + "/products/punching_machine.json");
    const Problem pb = compile_problem(product);
    Rng rng(3);
    const std::vector<int> sequence = ops::random_feasible(pb, rng);
    const MotionProgram program = build_motions(plan_tasks(pb, sequence, evaluate(pb, sequence, true), cell), cell);
    std::size_t samples = 0, moves = 0;
    for (auto _ : state) {
        const MotionCheck check = check_motions(program, cell);
        samples = check.samples;
        moves = check.moves;
    }
    state.counters["moves"] = static_cast<double>(moves);
    state.counters["poses"] = static_cast<double>(samples);
    state.counters["ms/move"] = benchmark::Counter(static_cast<double>(state.iterations() * moves),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The move of tests/collision/joint_path_planner_test.cpp: joint 1 turned 50° either way from the
// safe point, an 80 mm cube where the flange is at the safe point. Each iteration another seed.
void BM_PlanAroundABox(benchmark::State& state) {
    Workcell cell = punching_cell();
    const Pose& s = cell.safe_point;
    const JointAngles home =
        *inverse_kinematics(*cell.arm, frame_from_xyzrpy({s.x, s.y, s.z, s.rx, s.ry, s.rz}), JointAngles{}).joints;
    const auto flange = forward_kinematics(*cell.arm, home).p;
    cell.scene.push_back({"block", "obstacle", Pose{flange[0], flange[1], flange[2], 0, 0, 0}, {80, 80, 80}});
    const CellWorld world(cell);
    JointAngles from = home, to = home;
    from[0] += 50;
    to[0] -= 50;
    JointPathOptions options;
    std::size_t poses = 0, via = 0, found = 0;
    for (auto _ : state) {
        ++options.seed;
        const JointPath path = plan_joint_path(world, *cell.arm, from, to, Pose{}, "", options);
        poses += path.poses_checked;
        via += path.via.size();
        found += path.found ? 1 : 0;
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["found %"] = 100.0 * static_cast<double>(found) / n;
    state.counters["poses/plan"] = static_cast<double>(poses) / n;
    state.counters["via/plan"] = static_cast<double>(via) / n;
}

void BM_PlanThePillarCell(benchmark::State& state) {
    const Workcell cell = read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/punching_machine_obstacle.json");
    const Product product = read_product_file(std::string(ASMPLAN_DATA_DIR) + "/products/punching_machine.json");
    const Problem pb = compile_problem(product);
    Rng rng(3);
    const std::vector<int> sequence = ops::random_feasible(pb, rng);
    MotionProgram program = build_motions(plan_tasks(pb, sequence, evaluate(pb, sequence, true), cell), cell);
    std::size_t detours = 0, failures = 0;
    for (auto _ : state) {
        MotionProgram planned = program;
        const MotionCheck check = check_motions(planned, cell);
        const DetourOutcome outcome = plan_detours(planned, cell, check);
        benchmark::DoNotOptimize(check_motions(planned, cell));
        detours = outcome.detours.size();
        failures = outcome.failures.size();
    }
    state.counters["detours"] = static_cast<double>(detours);
    state.counters["refused"] = static_cast<double>(failures);
}

BENCHMARK(BM_CellPose);
BENCHMARK(BM_CellPoseWithParts);
BENCHMARK(BM_CheckProgram)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanAroundABox)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanThePillarCell)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace asmplan

BENCHMARK_MAIN();
