// SPDX-License-Identifier: Apache-2.0
// Benchmarks: exact solve of every bundled product; evaluations per second of mishra-deb.
// Run: make bench   (or build/bench/asmplan_bench --benchmark_filter=...)
#include <benchmark/benchmark.h>

#include <random>

#include "constraints/feasibility.hpp"
#include "experiments/product_generator.hpp"
#include "io/product_json.hpp"
#include "solvers/registry.hpp"

namespace asmplan {
namespace {

std::string path_of(const std::string& name) { return std::string(ASMPLAN_DATA_DIR) + "/products/" + name + ".json"; }

void BM_ExactSolve(benchmark::State& state, const std::string& name, const std::string& objective) {
    const Product product = read_product_file(path_of(name));
    const Problem pb = compile_problem(product);
    const Objective o = make_objective(objective, pb);
    for (auto _ : state) {
        const SolveResult r = run_solver("exact", pb, o, StopCondition{}, SolverOptions{});
        benchmark::DoNotOptimize(r.cost);
    }
}

void BM_EvaluateMishraDeb(benchmark::State& state, const std::string& name) {
    const Product product = read_product_file(path_of(name));
    const Problem pb = compile_problem(product);
    const Objective o = make_objective("mishra-deb", pb);
    std::mt19937_64 rng(1);
    std::vector<std::vector<int>> sequences(256);
    for (auto& s : sequences) {
        s.resize(static_cast<std::size_t>(pb.n));
        for (int i = 0; i < pb.n; ++i) s[static_cast<std::size_t>(i)] = i;
        std::shuffle(s.begin(), s.end(), rng);
    }
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(o.cost(evaluate(pb, sequences[k++ & 255])));
    }
    state.SetItemsProcessed(state.iterations());
}

// Evaluations per second of each algorithm on the 16-part punching machine (20,000 per run).
void BM_Solver(benchmark::State& state, const std::string& algo) {
    const Product product = read_product_file(path_of("punching_machine"));
    const Problem pb = compile_problem(product);
    const Objective o = make_objective("lakshman", pb);
    std::uint64_t evaluations = 0, seed = 1;
    for (auto _ : state) {
        StopCondition stop;
        stop.max_evaluations = 20000;
        SolverOptions options;
        options.seed = seed++;
        // Each algorithm's own iteration limits are raised so that the evaluation budget binds.
        for (const auto& p : find_solver(algo).params)
            if (p.name == "iterations" || p.name == "generations" || p.name == "cooling_steps" || p.name == "samples")
                options.params[p.name] = "1000000";
        const SolveResult r = run_solver(algo, pb, o, stop, options);
        evaluations += r.evaluations;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(evaluations));
}

// One default aco-shell run (10 ants x 100 iterations) on the 20-part rocker arm (Song et al. 2014).
void BM_ShellAntColony(benchmark::State& state) {
    const Product product = read_product_file(path_of("rocker_arm"));
    const Problem pb = compile_problem(product);
    const Objective o = make_objective("song", pb);
    std::uint64_t seed = 1, evaluations = 0;
    for (auto _ : state) {
        SolverOptions options;
        options.seed = seed++;
        const SolveResult r = run_solver("aco-shell", pb, o, StopCondition{}, options);
        evaluations += r.evaluations;
        benchmark::DoNotOptimize(r.cost);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(evaluations));
}

// find_feasible_sequence (greedy disassembly, and on an infeasible product the minimal blocking
// core) on generated products of state.range(0) parts with sparse interference: with
// keep_feasible (feasible) and without (here always infeasible), as `check` runs it.
void BM_Feasibility(benchmark::State& state, bool feasible) {
    GeneratorOptions o;
    o.parts = static_cast<int>(state.range(0));
    o.precedence_density = 3.0 / o.parts;
    o.stability_density = 4.0 / o.parts;
    o.interference = true;
    o.interference_density = 4.0 / o.parts;
    o.keep_feasible = feasible;
    const Problem pb = compile_problem(generate_product(5, o));
    bool found = false;
    for (auto _ : state) {
        const FeasibilityReport r = find_feasible_sequence(pb);
        found = r.witness.has_value();
        benchmark::DoNotOptimize(r.core.parts.size());
    }
    if (found != feasible) state.SkipWithError("the generated product's feasibility is not the expected one");
}

void BM_CompileShell(benchmark::State& state) {
    const Product product = read_product_file(path_of("rocker_arm"));
    for (auto _ : state) benchmark::DoNotOptimize(compile_problem(product).blockers[2][0]);
}

BENCHMARK(BM_ShellAntColony)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Feasibility, feasible, true)->Arg(200)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Feasibility, infeasible, false)->Arg(200)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompileShell)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ExactSolve, rocker_arm, std::string("rocker_arm"), std::string("song"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, ga, std::string("ga"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, sa, std::string("sa"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, gsa, std::string("gsa"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, cs, std::string("cs"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, ics, std::string("ics"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, aco, std::string("aco"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, aco_shell, std::string("aco-shell"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, pso, std::string("pso"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, ihs, std::string("ihs"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solver, random, std::string("random"))->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_ExactSolve, motor_drive, std::string("motor_drive"), std::string("lakshman"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExactSolve, punching_machine, std::string("punching_machine"), std::string("lakshman"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExactSolve, fourteen_component, std::string("fourteen_component"), std::string("mishra-deb"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExactSolve, eccentric_milling, std::string("eccentric_milling"), std::string("murali:w=1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExactSolve, wall_rack, std::string("wall_rack"), std::string("murali"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EvaluateMishraDeb, fourteen_component, std::string("fourteen_component"));
BENCHMARK_CAPTURE(BM_EvaluateMishraDeb, punching_machine, std::string("punching_machine"));

}  // namespace
}  // namespace asmplan

BENCHMARK_MAIN();
