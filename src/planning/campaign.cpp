// SPDX-License-Identifier: Apache-2.0
#include "planning/campaign.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include "io/product_json.hpp"
#include "planning/campaign_executors.hpp"
#include "planning/campaign_files.hpp"
#include "planning/defaults.hpp"
#include "planning/planner.hpp"
#include "planning/sources.hpp"
#include "solvers/registry.hpp"
#include "solvers/result_json.hpp"
#include "util/errors.hpp"
#include "util/file.hpp"
#include "util/hash.hpp"
#include "util/json_fields.hpp"
#include "util/parallel.hpp"
#include "util/program.hpp"

namespace asmplan {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace campaign_files;

namespace {

constexpr const char* manifest_format = "asmplan-campaign";
constexpr const char* state_format = "asmplan-campaign-state";
constexpr int format_version = 1;

std::vector<std::string> string_list(const json& v, const std::string& source, const std::string& field) {
    if (!v.is_array()) field_error(source, field, fmt::format("expected an array of strings, got {}", v.type_name()));
    std::vector<std::string> out;
    for (std::size_t k = 0; k < v.size(); ++k) out.push_back(string_field(v[k], source, fmt::format("{}[{}]", field, k)));
    return out;
}

// --- the products of a manifest -----------------------------------------------------------------

std::vector<std::pair<std::string, std::string>> expand_products(const CampaignManifest& m) {
    const fs::path base = m.source.empty() ? fs::current_path() : fs::absolute(m.source).parent_path();
    std::vector<std::pair<std::string, std::string>> out;  // (entry, path)
    for (std::size_t k = 0; k < m.products.size(); ++k) {
        const std::string& entry = m.products[k];
        const fs::path path = fs::path(entry).is_absolute() ? fs::path(entry) : base / entry;
        std::error_code ec;
        if (fs::is_directory(path, ec)) {
            std::vector<fs::path> files;
            for (const auto& e : fs::directory_iterator(path, ec))
                if (e.is_regular_file() && (e.path().extension() == ".json" || e.path().extension() == ".sop"))
                    files.push_back(e.path());
            std::sort(files.begin(), files.end());
            if (files.empty())
                field_error(m.source, fmt::format("products[{}]", k),
                            fmt::format("folder '{}' has no .json or .sop file", entry));
            for (const auto& f : files)
                out.emplace_back((fs::path(entry) / f.filename()).string(), fs::absolute(f).lexically_normal().string());
        } else if (fs::exists(path, ec)) {
            out.emplace_back(entry, fs::absolute(path).lexically_normal().string());
        } else {
            out.emplace_back(entry, entry);  // a bundled product's name (planning/sources.hpp)
        }
    }
    return out;
}

json stop_to_json(const StopCondition& stop) {
    return {
        {"max_seconds", stop.max_seconds}, {"max_evaluations", stop.max_evaluations}, {"max_iterations", stop.max_iterations}};
}

std::string id_of(const json& spec) { return hex_digest(fnv1a_64(spec.dump())); }

json run_to_state(const CampaignRun& r) {
    return {{"id", r.id},
            {"product", r.product},
            {"objective", r.objective},
            {"algorithm", r.algorithm},
            {"reference", r.reference},
            {"run", r.run},
            {"seed", r.seed},
            {"spec", r.spec}};
}

void write_state(const Campaign& c) {
    json products = json::array();
    for (const auto& p : c.products)
        products.push_back({{"entry", p.entry}, {"path", p.path}, {"name", p.name}, {"digest", p.digest}});
    json runs = json::array();
    for (const auto& r : c.runs) runs.push_back(run_to_state(r));
    const json state = {{"format", state_format},
                        {"version", format_version},
                        {"manifest", manifest_to_json(c.manifest)},
                        {"manifest_path", c.manifest.source},
                        {"products", products},
                        {"runs", runs}};
    write_text_file_atomic((fs::path(c.dir) / "campaign.json").string(), state.dump(1) + "\n");
}

}  // namespace

// --- the manifest -------------------------------------------------------------------------------

CampaignManifest parse_campaign_manifest(const std::string& text, const std::string& source) {
    const json doc = parse_json_text(text, source);
    if (!doc.is_object()) field_error(source, "(top level)", fmt::format("expected an object, got {}", doc.type_name()));
    static const std::set<std::string> allowed{"format",          "version",        "name",   "description", "products",
                                               "algorithms",      "objectives",     "runs",   "seed",        "time_limit",
                                               "max_evaluations", "max_iterations", "preset", "params",      "exact_seconds"};
    for (const auto& [key, value] : doc.items())
        if (!allowed.count(key)) field_error(source, key, "unknown field (see docs/campaigns.md)");
    if (doc.contains("format") && string_field(doc["format"], source, "format") != manifest_format)
        field_error(source, "format", fmt::format("is '{}'; expected '{}'", doc["format"].get<std::string>(), manifest_format));
    if (doc.contains("version") && integer_field(doc["version"], source, "version", 1, format_version) != format_version)
        field_error(source, "version", "unknown version");
    CampaignManifest m;
    m.source = source;
    m.config.threads = 1;
    for (const char* required : {"name", "products", "algorithms"})
        if (!doc.contains(required)) field_error(source, required, "is missing");
    m.name = string_field(doc["name"], source, "name", 200);
    if (m.name.empty() || m.name.find_first_of("\n\r\t") != std::string::npos)
        field_error(source, "name", "must be one non-empty line");
    m.products = string_list(doc["products"], source, "products");
    if (m.products.empty()) field_error(source, "products", "is empty");
    m.algorithms = string_list(doc["algorithms"], source, "algorithms");
    if (m.algorithms.empty()) field_error(source, "algorithms", "is empty");
    for (std::size_t k = 0; k < m.algorithms.size(); ++k) {
        try {
            find_solver(m.algorithms[k]);
        } catch (const InputError& e) {
            field_error(source, fmt::format("algorithms[{}]", k), e.what());
        }
        if (std::count(m.algorithms.begin(), m.algorithms.end(), m.algorithms[k]) > 1)
            field_error(source, fmt::format("algorithms[{}]", k), fmt::format("'{}' is listed twice", m.algorithms[k]));
    }
    m.config.algorithms = m.algorithms;
    if (doc.contains("objectives")) {
        m.objectives = string_list(doc["objectives"], source, "objectives");
        if (m.objectives.empty()) field_error(source, "objectives", "is empty");
    }
    if (doc.contains("runs")) m.config.runs = static_cast<int>(integer_field(doc["runs"], source, "runs", 1, max_runs));
    if (doc.contains("seed"))
        m.config.base_seed = static_cast<std::uint64_t>(integer_field(doc["seed"], source, "seed", 0, std::int64_t{1} << 62));
    if (doc.contains("time_limit"))
        m.config.stop.max_seconds = number_field(doc["time_limit"], source, "time_limit", 0, max_time_limit_seconds);
    if (doc.contains("max_evaluations"))
        m.config.stop.max_evaluations = static_cast<std::uint64_t>(
            integer_field(doc["max_evaluations"], source, "max_evaluations", 0, std::int64_t{1} << 62));
    if (doc.contains("max_iterations"))
        m.config.stop.max_iterations =
            static_cast<std::uint64_t>(integer_field(doc["max_iterations"], source, "max_iterations", 0, std::int64_t{1} << 62));
    if (!m.config.stop.limited())
        field_error(source, "time_limit", "a campaign's runs need a limit: give time_limit, max_evaluations or max_iterations");
    if (doc.contains("preset")) m.config.preset = string_field(doc["preset"], source, "preset", 100);
    if (doc.contains("params")) m.config.params = string_list(doc["params"], source, "params");
    if (doc.contains("exact_seconds"))
        m.config.exact_seconds = number_field(doc["exact_seconds"], source, "exact_seconds", 1e-3, max_time_limit_seconds);
    try {
        check_compare_params(m.config);
        for (const auto& a : m.algorithms) compare_options(find_solver(a), m.config);
    } catch (const InputError& e) {
        field_error(source, "params", e.what());
    }
    return m;
}

CampaignManifest read_campaign_manifest(const std::string& path) { return parse_campaign_manifest(read_text_file(path), path); }

json manifest_to_json(const CampaignManifest& m) {
    json j = {{"format", manifest_format}, {"version", format_version},  {"name", m.name},
              {"products", m.products},    {"algorithms", m.algorithms}, {"objectives", m.objectives},
              {"runs", m.config.runs},     {"seed", m.config.base_seed}, {"exact_seconds", m.config.exact_seconds},
              {"params", m.config.params}};
    if (m.config.stop.max_seconds > 0) j["time_limit"] = m.config.stop.max_seconds;
    if (m.config.stop.max_evaluations > 0) j["max_evaluations"] = m.config.stop.max_evaluations;
    if (m.config.stop.max_iterations > 0) j["max_iterations"] = m.config.stop.max_iterations;
    if (!m.config.preset.empty()) j["preset"] = m.config.preset;
    return j;
}

// --- the campaign -------------------------------------------------------------------------------

Campaign create_campaign(const CampaignManifest& manifest, const std::string& dir) {
    Campaign c;
    c.dir = fs::absolute(dir).lexically_normal().string();
    c.manifest = manifest;
    std::map<std::string, std::string> digests;  // digest -> entry
    for (const auto& [entry, path] : expand_products(manifest)) {
        CampaignProduct p{entry, path, "", ""};
        ProductSource source;
        source.path = path;
        CheckedProduct checked = check_product(read_product(source));
        p.name = checked.product.name;
        p.digest = product_digest(checked.product);
        if (const auto same = digests.find(p.digest); same != digests.end())
            field_error(manifest.source, "products", fmt::format("'{}' and '{}' are the same product", same->second, entry));
        digests[p.digest] = entry;
        // Kept for the runs this process makes, which would otherwise read and check it again.
        remember_campaign_product(p, std::move(checked));
        for (const auto& spec : manifest.objectives) {
            try {
                campaign_objective(p, spec);
            } catch (const InputError& e) {
                field_error(manifest.source, "objectives", fmt::format("'{}' for {}: {}", spec, entry, e.what()));
            }
        }
        c.products.push_back(p);
    }
    const json stop = stop_to_json(manifest.config.stop);
    for (int pi = 0; pi < static_cast<int>(c.products.size()); ++pi) {
        const CampaignProduct& p = c.products[static_cast<std::size_t>(pi)];
        const json product = {{"name", p.name}, {"digest", p.digest}};
        for (const auto& objective : manifest.objectives) {
            CampaignRun ref;
            ref.product = pi;
            ref.objective = objective;
            ref.algorithm = "exact";
            ref.reference = true;
            ref.spec = {{"kind", "reference"},
                        {"product", product},
                        {"objective", objective},
                        {"algorithm", "exact"},
                        {"stop", {{"max_seconds", manifest.config.exact_seconds}}}};
            ref.id = id_of(ref.spec);
            c.runs.push_back(ref);
            for (const auto& algorithm : manifest.algorithms) {
                const SolverOptions options = compare_options(find_solver(algorithm), manifest.config);
                for (int r = 0; r < manifest.config.runs; ++r) {
                    CampaignRun run;
                    run.product = pi;
                    run.objective = objective;
                    run.algorithm = algorithm;
                    run.run = r;
                    run.seed = manifest.config.base_seed + static_cast<std::uint64_t>(r);
                    run.spec = {{"kind", "run"},
                                {"product", product},
                                {"objective", objective},
                                {"algorithm", algorithm},
                                {"options", {{"preset", options.preset}, {"params", options.params}}},
                                {"run", r},
                                {"seed", run.seed},
                                {"stop", stop}};
                    run.id = id_of(run.spec);
                    c.runs.push_back(run);
                }
            }
        }
    }
    for (const char* sub : {"", "results", "claims"}) {
        std::error_code ec;
        fs::create_directories(fs::path(c.dir) / sub, ec);
        if (ec)
            throw IoError(
                fmt::format("cannot create the campaign folder {}: {}", (fs::path(c.dir) / sub).string(), ec.message()));
    }
    write_state(c);
    return c;
}

Campaign load_campaign(const std::string& dir) {
    const std::string path = (fs::path(dir) / "campaign.json").string();
    if (!regular_file(path))
        throw IoError(fmt::format("{}: not a campaign folder (no campaign.json); give the manifest to create it", dir));
    const json doc = parse_json_text(read_text_file(path), path);
    if (!doc.is_object() || doc.value("format", "") != state_format) field_error(path, "format", "is not a campaign state file");
    Campaign c;
    c.dir = fs::absolute(dir).lexically_normal().string();
    try {
        c.manifest = parse_campaign_manifest(doc.at("manifest").dump(), path);
        c.manifest.source = doc.value("manifest_path", "");
        for (const auto& p : doc.at("products"))
            c.products.push_back({p.at("entry").get<std::string>(), p.at("path").get<std::string>(),
                                  p.at("name").get<std::string>(), p.at("digest").get<std::string>()});
        for (const auto& r : doc.at("runs")) {
            CampaignRun run;
            run.id = r.at("id").get<std::string>();
            run.product = r.at("product").get<int>();
            run.objective = r.at("objective").get<std::string>();
            run.algorithm = r.at("algorithm").get<std::string>();
            run.reference = r.at("reference").get<bool>();
            run.run = r.at("run").get<int>();
            run.seed = r.at("seed").get<std::uint64_t>();
            run.spec = r.at("spec");
            if (run.product < 0 || run.product >= static_cast<int>(c.products.size()) || id_of(run.spec) != run.id)
                field_error(path, "runs", fmt::format("run {} does not match its specification", run.id));
            c.runs.push_back(std::move(run));
        }
    } catch (const json::exception& e) {
        field_error(path, "(campaign)", fmt::format("damaged: {}", e.what()));
    }
    return c;
}

Campaign open_campaign(const std::string& manifest_or_dir, const std::string& dir) {
    std::error_code ec;
    if (fs::is_directory(manifest_or_dir, ec)) {
        if (!dir.empty()) throw UsageError("--dir goes with a manifest; a campaign folder is given");
        return load_campaign(manifest_or_dir);
    }
    const CampaignManifest manifest = read_campaign_manifest(manifest_or_dir);
    const std::string folder =
        dir.empty()
            ? (fs::path(manifest_or_dir).parent_path() / (fs::path(manifest_or_dir).stem().string() + ".campaign")).string()
            : dir;
    return create_campaign(manifest, folder);
}

// --- status -------------------------------------------------------------------------------------

namespace {

enum class RunState { Done, Running, Queued, Missing };

// Where a run stands: done (a result), running (a live claim), queued (in a Slurm task still
// pending or running), else missing; with its claim, live or stale, when it has one.
std::pair<RunState, std::optional<Claim>> standing(const Campaign& campaign, const CampaignRun& run,
                                                   const std::set<std::string>& queued) {
    if (regular_file(result_path(campaign, run.id))) return {RunState::Done, std::nullopt};
    auto claim = read_claim(claim_path(campaign, run.id));
    if (claim && claim_alive(*claim)) return {RunState::Running, claim};
    return {queued.count(run.id) ? RunState::Queued : RunState::Missing, claim};
}

}  // namespace

CampaignStatus campaign_status(const Campaign& campaign) {
    CampaignStatus s;
    const std::set<std::string> queued = slurm_queued_runs(campaign.dir);
    std::set<std::string> ids;
    for (const auto& run : campaign.runs) {
        ids.insert(run.id);
        ++s.total;
        const auto [state, claim] = standing(campaign, run, queued);
        switch (state) {
            case RunState::Done: ++s.done; break;
            case RunState::Running:
                ++s.running;
                s.running_on.push_back(fmt::format("{} pid {}{}", claim->host, claim->pid,
                                                   claim->slurm_job.empty() ? "" : ", Slurm job " + claim->slurm_job));
                break;
            case RunState::Queued: ++s.queued; break;
            case RunState::Missing:
                ++s.missing;
                if (claim) ++s.stale_claims;
                break;
        }
    }
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::path(campaign.dir) / "results", ec))
        if (e.path().extension() == ".json" && e.path().filename().string().front() != '.' &&
            !ids.count(e.path().stem().string()))
            ++s.foreign_results;
    return s;
}

std::string format_campaign_status(const Campaign& campaign, const CampaignStatus& s) {
    std::string out = fmt::format(
        "campaign '{}' in {}: {} runs ({} products, {} algorithms, {} objectives, {} runs each, and "
        "one exact run per product and objective)\n",
        campaign.manifest.name, campaign.dir, s.total, campaign.products.size(), campaign.manifest.algorithms.size(),
        campaign.manifest.objectives.size(), campaign.manifest.config.runs);
    out += fmt::format("  done {}, running {}, queued {}, missing {}\n", s.done, s.running, s.queued, s.missing);
    if (s.stale_claims)
        out += fmt::format("  {} of the missing were claimed by a process that has ended (run again)\n", s.stale_claims);
    if (s.foreign_results)
        out += fmt::format("  {} results of runs the manifest no longer has (kept, not merged)\n", s.foreign_results);
    std::map<std::string, int> where;
    for (const auto& w : s.running_on) ++where[w.substr(0, w.find(" pid "))];
    for (const auto& [host, count] : where) out += fmt::format("  running on {}: {}\n", host, count);
    return out;
}

json to_json(const CampaignStatus& s) {
    return {{"total", s.total},
            {"done", s.done},
            {"running", s.running},
            {"missing", s.missing},
            {"queued", s.queued},
            {"stale_claims", s.stale_claims},
            {"foreign_results", s.foreign_results},
            {"running_on", s.running_on}};
}

std::vector<const CampaignRun*> missing_runs(const Campaign& campaign) {
    const std::set<std::string> queued = slurm_queued_runs(campaign.dir);
    std::vector<const CampaignRun*> out;
    for (const auto& run : campaign.runs)
        if (standing(campaign, run, queued).first == RunState::Missing) out.push_back(&run);
    return out;
}

const CampaignRun& find_run(const Campaign& campaign, const std::string& id) {
    for (const auto& run : campaign.runs)
        if (run.id == id) return run;
    throw UsageError(fmt::format("campaign {} has no run '{}'", campaign.dir, excerpt(id, 40)));
}

// --- running ------------------------------------------------------------------------------------

bool execute_run(const Campaign& campaign, const CampaignRun& run) {
    const std::string result_file = result_path(campaign, run.id), claim_file = claim_path(campaign, run.id);
    if (regular_file(result_file) || !take_claim(claim_file)) return false;
    struct DropClaim {
        const std::string& path;
        ~DropClaim() { ::unlink(path.c_str()); }
    } drop{claim_file};
    if (regular_file(result_file)) return false;  // finished by another process meanwhile
    const CampaignProduct& product = campaign.products[static_cast<std::size_t>(run.product)];
    const Problem& pb = campaign_product(product).problem;
    const Objective& objective = campaign_objective(product, run.objective);
    SolveResult result;
    json run_json;
    if (run.reference) {
        result = reference_run(pb, objective, campaign.manifest.config.exact_seconds);
        run_json = result_to_json(pb, objective, "exact", result, false);
    } else {
        SolverOptions options = compare_options(find_solver(run.algorithm), campaign.manifest.config);
        options.seed = run.seed;
        RunRecord record;
        record.algorithm = run.algorithm;
        record.run = run.run;
        record.seed = run.seed;
        record.result = run_solver(run.algorithm, pb, objective, campaign.manifest.config.stop, options);
        result = record.result;
        run_json = run_record_to_json(pb, objective, record, true);
    }
    const json doc = {{"format", result_format},  {"version", format_version}, {"id", run.id},
                      {"spec", run.spec},         {"host", this_host()},       {"pid", static_cast<long>(::getpid())},
                      {"slurm_job", slurm_job()}, {"finished", utc_now()},     {"summary", summary_of(result)},
                      {"run", run_json}};
    // The first result of a run is its result: one made twice (two processes that both found
    // its claim stale) is written once.
    return create_file_atomic(result_file, doc.dump() + "\n");
}

int run_campaign_locally(const Campaign& campaign, int threads, const CampaignProgress& progress, const std::atomic<bool>* stop) {
    drop_stale_claims_of_finished_runs(campaign);
    const std::vector<const CampaignRun*> todo = missing_runs(campaign);
    std::atomic<int> done{0}, ran{0};
    std::mutex progress_mutex;
    parallel_for(todo.size(), std::max(1, threads), [&](std::size_t k) {
        if (stop && stop->load()) return;
        if (execute_run(campaign, *todo[k])) ++ran;
        const int d = ++done;
        if (progress) {
            const std::lock_guard<std::mutex> lock(progress_mutex);
            progress(d, static_cast<int>(todo.size()));
        }
    });
    return ran.load();
}

// --- merging ------------------------------------------------------------------------------------

std::vector<CampaignComparison> merge_campaign(const Campaign& campaign, bool partial) {
    if (!partial) {
        const CampaignStatus s = campaign_status(campaign);
        if (s.done < s.total)
            throw IoError(
                fmt::format("{}: {} of {} runs are not done ({} running, {} missing); run the campaign to the end, or merge "
                            "with --partial",
                            campaign.dir, s.total - s.done, s.total, s.running, s.missing));
    }
    std::vector<CampaignComparison> out;
    const CampaignManifest& m = campaign.manifest;
    for (int pi = 0; pi < static_cast<int>(campaign.products.size()); ++pi) {
        const CampaignProduct& product = campaign.products[static_cast<std::size_t>(pi)];
        for (const auto& spec : m.objectives) {
            CampaignComparison group;
            group.product = product.entry;
            group.objective = spec;
            const Objective& objective = campaign_objective(product, spec);
            std::optional<double> optimum;
            std::vector<RunRecord> records;
            json runs = json::array();
            for (const auto& run : campaign.runs) {
                if (run.product != pi || run.objective != spec) continue;
                const auto stored = read_result(campaign, run);
                if (!stored) {
                    ++group.missing;
                    continue;
                }
                if (run.reference) {
                    if (stored->optimal) optimum = stored->result.value;
                    continue;
                }
                records.push_back({run.algorithm, run.run, run.seed, stored->result, false});
                runs.push_back(stored->run);
            }
            const CompareReport report = assemble_comparison(product.name, objective, optimum, std::move(records), m.algorithms);
            group.comparison = comparison_to_json(report, runs);
            group.text = format_comparison(report);
            out.push_back(std::move(group));
        }
    }
    return out;
}

}  // namespace asmplan
