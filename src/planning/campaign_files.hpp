// SPDX-License-Identifier: Apache-2.0
// The files of a campaign's folder, for planning/campaign.cpp and its executors: where a run's
// result and claim are, the claim a process takes before it makes a run (and whether a claim's
// process still lives), a result written and read back bit for bit, and the products read once
// per process. What other code needs of a campaign is planning/campaign.hpp.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "planning/campaign.hpp"
#include "planning/planner.hpp"

namespace asmplan::campaign_files {

inline constexpr const char* result_format = "asmplan-campaign-result";

std::string result_path(const Campaign& campaign, const std::string& id);
std::string claim_path(const Campaign& campaign, const std::string& id);
bool regular_file(const std::string& path);
std::string this_host();
std::string utc_now();
/// "JOB_TASK" of the Slurm array task this process runs in, "JOB" of a plain job, else empty.
std::string slurm_job();

/// 16 hex digits of the product's canonical document: its identity in a run's specification.
std::string product_digest(const Product& product);
/// The product read and checked once per process (a ValidationError when its file has changed
/// since the campaign was created), and its objectives by the manifest's specs.
const CheckedProduct& campaign_product(const CampaignProduct& product);
/// A product this process has just read and checked (create_campaign), kept for its runs.
void remember_campaign_product(const CampaignProduct& product, CheckedProduct checked);
const Objective& campaign_objective(const CampaignProduct& product, const std::string& spec);

struct Claim {
    std::string host, start, slurm_job;
    long pid = 0;
};
std::optional<Claim> read_claim(const std::string& path);
/// On this host by its pid and start time; elsewhere by Slurm's queue when the claim names a
/// job, else assumed alive (nothing here can tell).
bool claim_alive(const Claim& claim);
/// Creates the claim, or finds a live one (false). A stale claim is replaced; two processes that
/// both find it stale may both make the run, and its result is created once (the first wins).
bool take_claim(const std::string& path);
/// Removes the claims a killed process left beside the result it had written (killed between
/// creating the result and removing its claim), so that a finished campaign's claims folder is
/// empty.
void drop_stale_claims_of_finished_runs(const Campaign& campaign);

/// What a merge needs of a run's result, every number bit for bit (infinities and NaN as text).
nlohmann::json summary_of(const SolveResult& result);
struct StoredResult {
    SolveResult result;  ///< the fields a comparison's summary reads
    bool optimal = false;
    nlohmann::json run;  ///< as the comparison JSON lists it, with its history
};
std::optional<StoredResult> read_result(const Campaign& campaign, const CampaignRun& run);

}  // namespace asmplan::campaign_files
