// SPDX-License-Identifier: Apache-2.0
// The collision check (collision/cell_world.hpp, collision/motion_check.hpp): poses of the
// punching machine's cell checked per second (its GP7, a gripper and five scene boxes), and the
// whole check of a punching machine program.
// Run: build/bench/asmplan_collision_bench
#include <benchmark/benchmark.h>

#include <random>

#include "collision/motion_check.hpp"
#include "io/product_json.hpp"
#include "io/workcell_json.hpp"
#include "objective/metrics.hpp"
#include "solvers/operators.hpp"
#include "taskplan/task_plan.hpp"

namespace asmplan {
namespace {

Workcell punching_cell() { return read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/punching_machine.json"); }

// One pose: the arm's self-collision pairs, its capsules against the scene, the tool's three
// boxes against the scene and the arm (the pairs counted as "pairs").
void BM_CellPose(benchmark::State& state) {
    const Workcell cell = punching_cell();
    const CellWorld world(cell);
    std::mt19937 rng(1);
    std::vector<JointAngles> poses(1024);
    for (JointAngles& q : poses)
        for (std::size_t k = 0; k < q.size(); ++k)
            q[k] = std::uniform_real_distribution<double>(cell.arm->joints[k].lower_deg, cell.arm->joints[k].upper_deg)(rng);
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

BENCHMARK(BM_CellPose);
BENCHMARK(BM_CheckProgram)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace asmplan

BENCHMARK_MAIN();
