// SPDX-License-Identifier: Apache-2.0
// A benchmark campaign (docs/campaigns.md): a manifest of products, algorithms, objectives,
// seeds and limits, expanded into runs with stable ids, each run's result written atomically to
// a file of its own in the campaign's folder, so that the campaign can be killed at any moment
// and resumed without losing or repeating a run, and run anywhere that sees the folder: threads
// here, GNU parallel, or a Slurm job array (planning/campaign_executors.hpp).
//
// A run's id is 16 hex digits of the FNV-1a hash of its canonical specification (the product's
// content, not its path; the objective; the algorithm and its options; the seed; the limits), so
// a run keeps its id when the manifest grows, and a changed run is a new run. A comparison of a
// product and objective is the same set of runs as `compare` makes (seed + r for run r, the
// exact solver's run for the optimum), and `merge` builds the same report from them
// (experiments/compare.hpp's assemble_comparison).
//
// The folder: campaign.json (the manifest and its runs), results/ID.json (one per finished run),
// claims/ID.json (a run being carried out: host, process, Slurm job). A claim whose process has
// ended (kill -9, a cancelled array task) is stale: its run is missing and is run again.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/compare.hpp"

namespace asmplan {

struct CampaignManifest {
    std::string name;
    std::vector<std::string> products;  ///< files or folders (their .json and .sop files), or bundled names
    std::vector<std::string> algorithms;
    std::vector<std::string> objectives{"auto"};
    CompareConfig config;  ///< runs, base seed, stop per run, preset, params, exact_seconds (threads unused)
    std::string source;    ///< the manifest's path
};

/// Throws ValidationError naming the file and the field for anything wrong with the manifest.
CampaignManifest parse_campaign_manifest(const std::string& text, const std::string& source);
CampaignManifest read_campaign_manifest(const std::string& path);
nlohmann::json manifest_to_json(const CampaignManifest& manifest);

struct CampaignProduct {
    std::string entry;   ///< how the manifest names it (the file found in a folder, by its path)
    std::string path;    ///< what read_product reads: an absolute path, or a bundled name
    std::string name;    ///< the product's own name
    std::string digest;  ///< 16 hex digits of its canonical document
};

struct CampaignRun {
    std::string id;
    int product = 0;  ///< index into Campaign::products
    std::string objective;
    std::string algorithm;
    bool reference = false;  ///< the exact solver's run that supplies the optimum
    int run = 0;
    std::uint64_t seed = 0;
    nlohmann::json spec;  ///< what the id is the hash of
};

struct Campaign {
    std::string dir;
    CampaignManifest manifest;
    std::vector<CampaignProduct> products;
    std::vector<CampaignRun> runs;
};

/// Expands the manifest into runs (every product is read and checked, so a bad one is an error
/// now, not on a cluster node) and writes DIR/campaign.json; results already in DIR are kept.
Campaign create_campaign(const CampaignManifest& manifest, const std::string& dir);
/// The campaign of a folder create_campaign wrote.
Campaign load_campaign(const std::string& dir);
/// A manifest file (expanded into `dir`, or beside it in NAME.campaign when `dir` is empty) or
/// a campaign folder.
Campaign open_campaign(const std::string& manifest_or_dir, const std::string& dir = {});

struct CampaignStatus {
    int total = 0, done = 0, running = 0, missing = 0;
    int queued = 0;                       ///< in a Slurm array task still pending or running, not yet claimed
    int stale_claims = 0;                 ///< claims whose process has ended: counted missing
    int foreign_results = 0;              ///< results in the folder of runs the manifest no longer has
    std::vector<std::string> running_on;  ///< "host pid" (and Slurm job) of each live claim
};
CampaignStatus campaign_status(const Campaign& campaign);
std::string format_campaign_status(const Campaign& campaign, const CampaignStatus& status);
nlohmann::json to_json(const CampaignStatus& status);

/// The runs with neither a result nor a live claim nor a place in a queued Slurm task, in the
/// campaign's order.
std::vector<const CampaignRun*> missing_runs(const Campaign& campaign);

/// Carries out one run unless it is done or claimed by a live process: claims it, runs it,
/// writes its result atomically, drops the claim. Returns whether it ran. Products are read
/// once per process.
bool execute_run(const Campaign& campaign, const CampaignRun& run);
const CampaignRun& find_run(const Campaign& campaign, const std::string& id);

/// Every missing run on `threads` threads; `progress(done, total)` after each; `stop` ends the
/// campaign after the runs under way.
using CampaignProgress = std::function<void(int, int)>;
int run_campaign_locally(const Campaign& campaign, int threads, const CampaignProgress& progress = {},
                         const std::atomic<bool>* stop = nullptr);

/// One comparison of the campaign (a product and an objective), as `compare` reports it.
struct CampaignComparison {
    std::string product, objective;
    int missing = 0;
    nlohmann::json comparison;  ///< as `compare --json --history` writes it
    std::string text;           ///< as `compare` prints it
};
/// Refuses (IoError naming the count) while runs are missing, unless `partial`.
std::vector<CampaignComparison> merge_campaign(const Campaign& campaign, bool partial);

}  // namespace asmplan
