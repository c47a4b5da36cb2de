// SPDX-License-Identifier: Apache-2.0
#include "planning/campaign_files.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "io/product_json.hpp"
#include "planning/defaults.hpp"
#include "planning/sources.hpp"
#include "util/errors.hpp"
#include "util/file.hpp"
#include "util/hash.hpp"
#include "util/json_fields.hpp"
#include "util/program.hpp"

namespace asmplan::campaign_files {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A double written so that it reads back bit for bit, infinities and NaN included (JSON has none).
json exact_number(double x) {
    if (std::isfinite(x)) return x;
    return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}

double read_exact_number(const json& v, const std::string& source, const std::string& field) {
    if (v.is_number()) return v.get<double>();
    if (v == "inf") return INFINITY;
    if (v == "-inf") return -INFINITY;
    if (v == "nan") return NAN;
    field_error(source, field, fmt::format("expected a number, got {}", excerpt(v)));
}

// A process's start time in clock ticks since boot (/proc/PID/stat field 22): with the pid it
// names the process, even after the pid is reused.
std::string process_start(long pid) {
    std::ifstream in(fmt::format("/proc/{}/stat", pid));
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) return "";
    std::istringstream fields(stat.substr(close + 2));
    std::string field;
    for (int k = 3; k <= 22 && fields >> field; ++k)
        if (k == 22) return field;
    return "";
}

std::string environment(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

struct LoadedProduct {
    CheckedProduct checked;
    std::map<std::string, Objective> objectives;  // by the manifest's spec
};

std::mutex products_mutex;
std::map<std::string, std::unique_ptr<LoadedProduct>> products_read;

std::string product_key(const CampaignProduct& p) { return p.path + "\n" + p.digest; }

// Holding products_mutex.
LoadedProduct& loaded(const CampaignProduct& p) {
    auto& slot = products_read[product_key(p)];
    if (!slot) {
        ProductSource source;
        source.path = p.path;
        auto read = std::make_unique<LoadedProduct>(LoadedProduct{check_product(read_product(source)), {}});
        if (product_digest(read->checked.product) != p.digest)
            throw ValidationError(
                fmt::format("{}: the product changed since the campaign was created; run `asmplan campaign run` "
                            "with its manifest again, which makes the changed product's runs new runs",
                            p.entry));
        slot = std::move(read);
    }
    return *slot;
}

}  // namespace

std::string this_host() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
    return name;
}

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    ::gmtime_r(&now, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return text;
}

std::string slurm_job() {
    const std::string array = environment("SLURM_ARRAY_JOB_ID");
    return array.empty() ? environment("SLURM_JOB_ID") : array + "_" + environment("SLURM_ARRAY_TASK_ID");
}

std::string result_path(const Campaign& c, const std::string& id) {
    return (fs::path(c.dir) / "results" / (id + ".json")).string();
}
std::string claim_path(const Campaign& c, const std::string& id) {
    return (fs::path(c.dir) / "claims" / (id + ".json")).string();
}

bool regular_file(const std::string& path) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::string product_digest(const Product& product) { return hex_digest(fnv1a_64(product_document(product).dump())); }

const CheckedProduct& campaign_product(const CampaignProduct& product) {
    const std::lock_guard<std::mutex> lock(products_mutex);
    return loaded(product).checked;
}

void remember_campaign_product(const CampaignProduct& product, CheckedProduct checked) {
    const std::lock_guard<std::mutex> lock(products_mutex);
    auto& slot = products_read[product_key(product)];
    if (!slot) slot = std::make_unique<LoadedProduct>(LoadedProduct{std::move(checked), {}});
}

const Objective& campaign_objective(const CampaignProduct& product, const std::string& spec) {
    const std::lock_guard<std::mutex> lock(products_mutex);
    LoadedProduct& p = loaded(product);
    auto found = p.objectives.find(spec);
    if (found == p.objectives.end())
        found =
            p.objectives.emplace(spec, make_objective(resolve_objective_spec(spec, p.checked.problem), p.checked.problem)).first;
    return found->second;
}

// --- claims -------------------------------------------------------------------------------------

std::optional<Claim> read_claim(const std::string& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const json j = json::parse(text, nullptr, false);
    if (!j.is_object()) return Claim{};  // being written, or damaged: its owner is unknown
    Claim c;
    c.host = j.value("host", "");
    c.pid = j.value("pid", 0L);
    c.start = j.value("start", "");
    c.slurm_job = j.value("slurm_job", "");
    return c;
}

bool claim_alive(const Claim& c) {
    if (c.host.empty()) return true;
    if (c.host == this_host()) return c.pid > 0 && !c.start.empty() && process_start(c.pid) == c.start;
    if (c.slurm_job.empty()) return true;
    const auto squeue = find_program("squeue");
    if (!squeue) return true;
    ProgramRun run;
    run.argv = {*squeue, "-h", "-o", "%T", "-j", c.slurm_job};
    run.seconds = 30;
    const ProgramOutcome out = run_program(run);
    if (out.exit_code != 0) return out.error.find("Invalid job id") == std::string::npos;
    return out.output.find_first_not_of(" \n") != std::string::npos;
}

bool take_claim(const std::string& path) {
    const json mine = {{"host", this_host()},
                       {"pid", static_cast<long>(::getpid())},
                       {"start", process_start(::getpid())},
                       {"slurm_job", slurm_job()},
                       {"since", utc_now()}};
    // Created whole or not at all: a claim cut short by kill -9 would name no owner and so
    // count as alive for ever.
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (create_file_atomic(path, mine.dump() + "\n")) return true;
        const auto claim = read_claim(path);
        if (claim && claim_alive(*claim)) return false;
        ::unlink(path.c_str());
    }
    return false;
}

void drop_stale_claims_of_finished_runs(const Campaign& campaign) {
    for (const auto& run : campaign.runs) {
        const std::string claim_file = claim_path(campaign, run.id);
        if (!regular_file(claim_file) || !regular_file(result_path(campaign, run.id))) continue;
        const auto claim = read_claim(claim_file);
        if (claim && !claim_alive(*claim)) ::unlink(claim_file.c_str());
    }
}

// --- results ------------------------------------------------------------------------------------

json summary_of(const SolveResult& r) {
    return {{"status", std::string(to_string(r.status))},
            {"optimal", r.status == Status::Optimal},
            {"value", exact_number(r.value)},
            {"cost", exact_number(r.cost)},
            {"population_mean_value", exact_number(r.population_mean_value)},
            {"evaluations", r.evaluations},
            {"evaluations_to_best", r.evaluations_to_best},
            {"seconds", exact_number(r.seconds)},
            {"seconds_to_best", exact_number(r.seconds_to_best)},
            {"feasible", r.metrics.feasible}};
}

std::optional<StoredResult> read_result(const Campaign& c, const CampaignRun& r) {
    const std::string path = result_path(c, r.id);
    if (!regular_file(path)) return std::nullopt;
    const json doc = parse_json_text(read_text_file(path), path);
    if (!doc.is_object() || doc.value("format", "") != result_format) field_error(path, "format", "is not a campaign result");
    if (doc.value("id", "") != r.id) field_error(path, "id", fmt::format("is not {}", r.id));
    const json& s = doc.at("summary");
    StoredResult out;
    out.optimal = s.value("optimal", false);
    SolveResult& res = out.result;
    res.value = read_exact_number(s.at("value"), path, "summary.value");
    res.cost = read_exact_number(s.at("cost"), path, "summary.cost");
    res.population_mean_value = read_exact_number(s.at("population_mean_value"), path, "summary.population_mean_value");
    res.evaluations = s.at("evaluations").get<std::uint64_t>();
    res.evaluations_to_best = s.at("evaluations_to_best").get<std::uint64_t>();
    res.seconds = read_exact_number(s.at("seconds"), path, "summary.seconds");
    res.seconds_to_best = read_exact_number(s.at("seconds_to_best"), path, "summary.seconds_to_best");
    res.metrics.feasible = s.value("feasible", false);
    res.seed = r.seed;
    if (out.optimal) res.status = Status::Optimal;
    out.run = doc.at("run");
    return out;
}

}  // namespace asmplan::campaign_files
