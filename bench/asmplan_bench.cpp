// Benchmarks: exact solve of every bundled product; evaluations per second of mishra-deb.
// Run: make bench   (or build/bench/asmplan_bench --benchmark_filter=...)
#include <benchmark/benchmark.h>

#include <random>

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
