// SPDX-License-Identifier: Apache-2.0
#include "planning/campaign_executors.hpp"

#include "planning/campaign_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "util/errors.hpp"
#include "util/file.hpp"
#include "util/program.hpp"

namespace asmplan {

namespace fs = std::filesystem;

namespace {

bool plain_path(const std::string& path) {
    return !path.empty() && std::all_of(path.begin(), path.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '+' || c == '-';
    });
}

std::string run_list_text(const std::vector<const CampaignRun*>& runs) {
    std::string text;
    for (const auto* r : runs) text += r->id + "\n";
    return text;
}

// The next free DIR/slurm/submission-N.
fs::path next_submission(const Campaign& campaign) {
    const fs::path slurm = fs::path(campaign.dir) / "slurm";
    for (int n = 1;; ++n) {
        fs::path candidate = slurm / fmt::format("submission-{}", n);
        std::error_code ec;
        if (!fs::exists(candidate, ec)) return candidate;
    }
}

// The time a run may take: its own limit (or the exact run's) with room to start and write.
double seconds_for(const Campaign& campaign, const CampaignRun& run, double given) {
    if (given > 0) return given;
    const double limit = run.reference ? campaign.manifest.config.exact_seconds : campaign.manifest.config.stop.max_seconds;
    return limit > 0 ? 1.5 * limit + 30 : 600;
}

}  // namespace

std::string shell_word(const std::string& text, const std::string& what) {
    std::string out = "'";
    for (unsigned char c : text) {
        if (c < 0x20 || c == 0x7f)
            throw IoError(fmt::format("{} contains a control character; it cannot go into a batch script", what));
        if (c == '\'') out += "'\\''";
        else out += static_cast<char>(c);
    }
    return out + "'";
}

int run_campaign_with_gnu_parallel(const Campaign& campaign, int jobs, const std::string& asmplan_program) {
    const auto parallel = find_program("parallel");
    if (!parallel)
        throw IoError("GNU parallel is not installed (Debian package parallel); or run the campaign with --executor local");
    if (!plain_path(asmplan_program))
        throw IoError(
            fmt::format("GNU parallel runs its jobs through a shell, and the path of asmplan ({}) has characters other than "
                        "letters, digits and / . _ + -; use --executor local, or install asmplan under a plain path",
                        asmplan_program));
    campaign_files::drop_stale_claims_of_finished_runs(campaign);
    const std::vector<const CampaignRun*> todo = missing_runs(campaign);
    if (todo.empty()) return 0;
    const std::string list = (fs::path(campaign.dir) / "parallel-runs.txt").string();
    write_text_file_atomic(list, run_list_text(todo));
    // Several runs per job, so that a job's start (a process that reads the campaign and checks
    // its product) is shared by them, and still eight jobs per slot to keep the slots even.
    const std::size_t slots = static_cast<std::size_t>(std::max(1, jobs));
    const std::size_t per_job = std::clamp<std::size_t>(todo.size() / (8 * slots), 1, 50);
    ProgramRun run;
    // The ids are appended to each job's command line (no {}), up to per_job of them.
    run.argv = {*parallel,       "--will-cite", "--halt",  "never", "-N", std::to_string(per_job), "-j", std::to_string(slots),
                asmplan_program, "campaign",    "run-one", "::::",  list};
    run.environment["ASMPLAN_CAMPAIGN_DIR"] = campaign.dir;
    run.seconds = 1e9;
    const ProgramOutcome outcome = run_program(run);
    if (outcome.exit_code != 0)
        throw IoError(fmt::format("GNU parallel: {} of the jobs failed{}",
                                  outcome.exit_code < 0 ? std::string("some") : std::to_string(outcome.exit_code),
                                  outcome.error.empty() ? "" : ":\n" + outcome.error.substr(0, 4000)));
    return static_cast<int>(todo.size());
}

SlurmOutcome submit_campaign_to_slurm(const Campaign& campaign, const SlurmSubmission& s, const std::string& asmplan_program) {
    if (s.runs_per_task < 1) throw UsageError("--runs-per-task: at least 1");
    SlurmOutcome out;
    campaign_files::drop_stale_claims_of_finished_runs(campaign);
    const std::vector<const CampaignRun*> todo = missing_runs(campaign);
    out.runs = static_cast<int>(todo.size());
    if (todo.empty()) return out;
    const auto sbatch = find_program("sbatch");
    if (!sbatch && !s.dry_run) throw IoError("sbatch is not on PATH (Debian package slurm-client, or the cluster's Slurm)");
    if (campaign.dir.find('%') != std::string::npos)
        throw IoError(
            fmt::format("{}: Slurm reads '%' in an output path as a pattern; use a campaign folder without it", campaign.dir));
    out.tasks = (out.runs + s.runs_per_task - 1) / s.runs_per_task;
    double longest_task = 0;
    for (int t = 0; t < out.tasks; ++t) {
        double seconds = 0;
        for (int k = t * s.runs_per_task; k < std::min(out.runs, (t + 1) * s.runs_per_task); ++k)
            seconds += seconds_for(campaign, *todo[static_cast<std::size_t>(k)], s.seconds_per_run);
        longest_task = std::max(longest_task, seconds);
    }
    const fs::path folder = next_submission(campaign);
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw IoError(fmt::format("cannot create {}: {}", folder.string(), ec.message()));
    out.run_list = (folder / "runs.txt").string();
    out.script = (folder / "job.sh").string();
    write_text_file_atomic(out.run_list, run_list_text(todo));
    const std::string script = fmt::format(
        "#!/bin/sh\n"
        "# An asmplan campaign: array task i makes the runs on lines i*{}+1 .. (i+1)*{} of runs.txt.\n"
        "# Written by `asmplan campaign submit`; sbatch's options are on its command line (job.txt).\n"
        "exec {} campaign run-task --dir {} --list {} --runs-per-task {} --index \"$SLURM_ARRAY_TASK_ID\"\n",
        s.runs_per_task, s.runs_per_task, shell_word(asmplan_program, "the path of asmplan"),
        shell_word(campaign.dir, "the campaign folder"), shell_word(out.run_list, "the run list"), s.runs_per_task);
    write_text_file_atomic(out.script, script);
    fs::permissions(out.script, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read, ec);
    const int minutes = static_cast<int>(std::ceil(longest_task / 60.0)) + 1;
    out.sbatch = {sbatch ? *sbatch : "sbatch",
                  "--parsable",
                  "--job-name=asmplan-campaign",
                  fmt::format("--array=0-{}{}", out.tasks - 1, s.max_running > 0 ? fmt::format("%{}", s.max_running) : ""),
                  fmt::format("--time={}", minutes),
                  "--cpus-per-task=1",
                  "--ntasks=1",
                  fmt::format("--output={}", (folder / "task-%a.out").string())};
    if (!s.partition.empty()) out.sbatch.push_back("--partition=" + s.partition);
    if (!s.account.empty()) out.sbatch.push_back("--account=" + s.account);
    if (s.memory_mb > 0) out.sbatch.push_back(fmt::format("--mem-per-cpu={}", s.memory_mb));
    out.sbatch.push_back(out.script);
    std::string recorded;
    for (const auto& a : out.sbatch) recorded += a + "\n";
    write_text_file_atomic((folder / "job.txt").string(), recorded);
    if (s.dry_run) return out;
    ProgramRun run;
    run.argv = out.sbatch;
    run.seconds = 120;
    const ProgramOutcome submitted = run_program(run);
    if (submitted.exit_code != 0)
        throw IoError(
            fmt::format("sbatch refused the job array: {}", submitted.error.empty() ? submitted.output : submitted.error));
    out.job_id = submitted.output.substr(0, submitted.output.find_first_of(";\n"));
    const nlohmann::json record = {
        {"job_id", out.job_id}, {"runs_per_task", s.runs_per_task}, {"tasks", out.tasks}, {"runs", out.runs}};
    write_text_file_atomic((folder / "submission.json").string(), record.dump(2) + "\n");
    return out;
}

std::set<std::string> slurm_queued_runs(const std::string& campaign_dir) {
    std::set<std::string> queued;
    const fs::path slurm = fs::path(campaign_dir) / "slurm";
    std::error_code ec;
    if (!fs::is_directory(slurm, ec)) return queued;
    const auto squeue = find_program("squeue");
    if (!squeue) return queued;
    for (const auto& entry : fs::directory_iterator(slurm, ec)) {
        const fs::path record_file = entry.path() / "submission.json";
        if (!fs::is_regular_file(record_file, ec)) continue;
        const nlohmann::json record = nlohmann::json::parse(read_text_file(record_file.string()), nullptr, false);
        if (!record.is_object() || !record.contains("job_id") || !record["job_id"].is_string()) continue;
        const std::string job = record["job_id"].get<std::string>();
        const int per_task = record.value("runs_per_task", 1);
        ProgramRun run;
        run.argv = {*squeue, "-h", "-r", "-o", "%K %T", "-j", job};
        run.seconds = 60;
        const ProgramOutcome listed = run_program(run);
        if (listed.exit_code != 0) continue;  // the job has left the queue
        std::vector<std::string> ids;
        std::istringstream lines(read_text_file((entry.path() / "runs.txt").string()));
        for (std::string id; std::getline(lines, id);) ids.push_back(id);
        std::istringstream tasks(listed.output);
        std::string task, state;
        while (tasks >> task >> state) {
            if (state == "COMPLETED" || state == "CANCELLED" || state == "FAILED" || state == "TIMEOUT" ||
                state == "OUT_OF_MEMORY" || state == "NODE_FAIL" || state == "PREEMPTED" || state == "BOOT_FAIL" ||
                state == "DEADLINE")
                continue;
            char* end = nullptr;
            const long index = std::strtol(task.c_str(), &end, 10);
            if (end == task.c_str() || *end != '\0' || index < 0) continue;
            for (long k = index * per_task; k < (index + 1) * per_task && k < static_cast<long>(ids.size()); ++k)
                queued.insert(ids[static_cast<std::size_t>(k)]);
        }
    }
    return queued;
}

int run_campaign_task(const Campaign& campaign, const std::string& run_list, int index, int count) {
    if (index < 0 || count < 1) throw UsageError("--index: 0 or more; --runs-per-task: 1 or more");
    std::istringstream in(read_text_file(run_list));
    std::string id;
    int line = 0, ran = 0;
    while (std::getline(in, id)) {
        if (line >= index * count && line < (index + 1) * count && !id.empty())
            ran += execute_run(campaign, find_run(campaign, id));
        ++line;
    }
    return ran;
}

}  // namespace asmplan
