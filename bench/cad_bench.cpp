// SPDX-License-Identifier: Apache-2.0
// The CAD import's speed (issue: AS1 under 2 s, 100 parts under 60 s on this machine):
// AS1 as bundled, assemblies built here with OpenCASCADE (a base plate with 16 to 166
// bolt-washer-nut sets through it: 49 to 499 parts), and the real files of ../shared/cad/real. Run: build/bench/asmplan_cad_bench
// [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../tests/support/step_builder.hpp"
#include "cad/cad_import.hpp"
#include "cad/step_part21.hpp"
#include "util/file.hpp"

namespace {

using namespace asmplan;

// A base plate with `sets` bolt-washer-nut sets through it, in rows of 11: 1 + 3 sets parts.
std::string bolted_plate_file(int sets) {
    const std::string file =
        (std::filesystem::temp_directory_path() / ("asmplan_bench_" + std::to_string(1 + 3 * sets) + "_parts.step")).string();
    if (std::filesystem::exists(file)) return file;
    std::vector<testing::StepPart> parts;
    const int rows = (sets + 10) / 11;
    TopoDS_Shape plate = testing::box(0, 0, 0, 660, 60.0 * rows, 10);
    std::vector<std::pair<double, double>> holes;
    for (int k = 0; k < sets; ++k) holes.push_back({30.0 + 60.0 * (k % 11), 30.0 + 60.0 * (k / 11)});
    for (const auto& [x, y] : holes) plate = testing::cut(plate, testing::cylinder_z(x, y, -1, 11, 4));
    parts.push_back({"base plate", plate});
    int k = 0;
    for (const auto& [x, y] : holes) {
        ++k;
        parts.push_back({"bolt " + std::to_string(k),
                         testing::fuse(testing::cylinder_z(x, y, -12, 12, 4), testing::cylinder_z(x, y, 12, 17, 7))});
        parts.push_back({"washer " + std::to_string(k),
                         testing::cut(testing::cylinder_z(x, y, 10, 12, 8), testing::cylinder_z(x, y, 9, 13, 4))});
        parts.push_back({"nut " + std::to_string(k), testing::cut(testing::box(x - 6.5, y - 6.5, -6, x + 6.5, y + 6.5, 0),
                                                                  testing::cylinder_z(x, y, -7, 1, 4))});
    }
    testing::write_step_assembly(file, "bolted_plate", parts);
    return file;
}

const std::string& hundred_part_file() {
    static const std::string path = bolted_plate_file(33);
    return path;
}

void report_stages(benchmark::State& state, const CadImport& c) {
    state.counters["parts"] = static_cast<double>(c.product.size());
    state.counters["read_s"] = c.read_seconds;
    state.counters["sweep_s"] = c.sweep_seconds;
    state.counters["overlap_s"] = c.overlap_seconds;
    state.counters["contact_s"] = c.contact_seconds;
    state.counters["overlaps"] = static_cast<double>(c.overlaps.size());
}

void BM_ImportAs1(benchmark::State& state) {
    CadImportOptions options;
    options.threads = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(import_cad(std::string(ASMPLAN_DATA_DIR) + "/../../shared/cad/as1-oc-214.stp", options));
}
BENCHMARK(BM_ImportAs1)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Import100Parts(benchmark::State& state) {
    const std::string& file = hundred_part_file();
    CadImportOptions options;
    options.threads = static_cast<int>(state.range(0));
    for (auto _ : state) report_stages(state, import_cad(file, options));
}
BENCHMARK(BM_Import100Parts)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

// Import time per part count (issue 29's bench): 49, 100, 199 and 499 parts, on both cores.
void BM_ImportBoltedPlate(benchmark::State& state) {
    const std::string file = bolted_plate_file(static_cast<int>(state.range(0)));
    for (auto _ : state) report_stages(state, import_cad(file));
}
BENCHMARK(BM_ImportBoltedPlate)->Arg(16)->Arg(33)->Arg(66)->Arg(166)->Unit(benchmark::kMillisecond)->Iterations(1);

// The real files of ../shared/cad/real (skipped where that folder is absent), with the options
// their table in docs/cad-import.md gives.
void BM_ImportRealFile(benchmark::State& state, const char* name) {
    const std::string path = std::string(ASMPLAN_DATA_DIR) + "/../../shared/cad/real/" + name;
    if (!std::filesystem::is_regular_file(path)) {
        state.SkipWithError("../shared/cad/real is absent");
        return;
    }
    CadImportOptions options;
    if (std::string(name) == "as1_pe_203.stp") options.mesh.length_unit_mm = 1;
    if (std::string(name) == "occt_bug31670_russian.stp") options.mesh.codepage = "cp1251";
    for (auto _ : state) report_stages(state, import_cad(path, options));
}
BENCHMARK_CAPTURE(BM_ImportRealFile, creo_as1, "as1_pe_203.stp")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportRealFile, ideas_as1, "occt_trj7_as1-id-214.stp")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportRealFile, inventor, "occt_trj5_s1-in-214.stp")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportRealFile, catia, "occt_trj3_s1-db-214.stp")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportRealFile, solidworks_extruder, "cf_extruder_unit.STEP")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportRealFile, solidworks_powertrain, "cf_powertrain_unit.STEP")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportRealFile, fusion_arm, "lcr_arm.step")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ImportRealFile, russian, "occt_bug31670_russian.stp")->Unit(benchmark::kMillisecond)->Iterations(1);

// The bounds scan every STEP file meets before OpenCASCADE (cad/step_part21.hpp), alone: AS1,
// the 100-part assembly, and the largest real file of ../shared/cad/real when present.
void BM_ScanStepPart21(benchmark::State& state, std::string (*file)()) {
    const std::string path = file();  // when the benchmark runs, not when the program starts
    if (!std::filesystem::is_regular_file(path)) {
        state.SkipWithError((path + " is absent").c_str());
        return;
    }
    const std::string text = read_text_file(path);
    for (auto _ : state) benchmark::DoNotOptimize(scan_step_part21(text, path));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
}
std::string as1_file() { return std::string(ASMPLAN_DATA_DIR) + "/../../shared/cad/as1-oc-214.stp"; }
std::string hundred_parts_file() { return hundred_part_file(); }
std::string fusion_arm_file() { return std::string(ASMPLAN_DATA_DIR) + "/../../shared/cad/real/lcr_arm.step"; }
BENCHMARK_CAPTURE(BM_ScanStepPart21, as1, &as1_file)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ScanStepPart21, hundred_parts, &hundred_parts_file)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ScanStepPart21, fusion_arm, &fusion_arm_file)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
