// SPDX-License-Identifier: Apache-2.0
// campaign: benchmark campaigns that outlive one process and one machine (docs/campaigns.md).
#include "cli/common.hpp"
#include "cli/interrupt.hpp"

#include <fmt/format.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cli/progress.hpp"
#include "planning/campaign.hpp"
#include "planning/campaign_executors.hpp"
#include "util/errors.hpp"
#include "util/data_paths.hpp"
#include "util/file.hpp"

namespace asmplan::cli {

using nlohmann::json;

namespace {

struct CampaignArgs {
    std::string target, dir, executor = "local", list, out_file, out_dir;
    std::vector<std::string> run_ids;
    int threads = 1, jobs = 2, index = 0, runs_per_task = 1;
    bool json = false, history = false, partial = false, slurm = false;
    SlurmSubmission submission;
};

// This program, for the jobs GNU parallel and Slurm start.
std::string this_program() {
    std::string path = running_module_path();
    if (path.empty()) throw IoError("cannot find the path of this asmplan program (/proc/self/exe)");
    return path;
}

int run(const CampaignArgs& a, Context& context) {
    const Campaign campaign = open_campaign(a.target, a.dir);
    const CampaignStatus before = campaign_status(campaign);
    context.out << format_campaign_status(campaign, before);
    if (a.executor == "parallel") {
        const int runs = run_campaign_with_gnu_parallel(campaign, a.jobs, this_program());
        context.out << fmt::format("GNU parallel made {} runs with {} jobs at once\n", runs, a.jobs);
    } else if (a.executor == "local") {
        const InterruptScope interrupt;
        ProgressBar bar(context.err, context.show_progress());
        const int ran = run_campaign_locally(
            campaign, a.threads,
            [&](int done, int total) { bar.update(static_cast<double>(done) / total, fmt::format("{}/{} runs", done, total)); },
            interrupt.flag());
        bar.finish();
        context.out << fmt::format("made {} runs on {} thread{}\n", ran, a.threads, a.threads == 1 ? "" : "s");
        if (interrupt.interrupted()) {
            context.err << "asmplan: interrupted: the finished runs are kept; run the campaign again to make the rest\n";
            return exit_interrupted;
        }
    } else {
        throw UsageError(
            fmt::format("--executor: '{}' is not one of local, parallel (Slurm: `asmplan campaign submit --slurm`)", a.executor));
    }
    const CampaignStatus after = campaign_status(campaign);
    context.out << fmt::format("done {}, running {}, queued {}, missing {}\n", after.done, after.running, after.queued,
                               after.missing);
    return exit_ok;
}

int status(const CampaignArgs& a, std::ostream& out) {
    const Campaign campaign = open_campaign(a.target, a.dir);
    const CampaignStatus s = campaign_status(campaign);
    out << (a.json ? to_json(s).dump(2) + "\n" : format_campaign_status(campaign, s));
    return exit_ok;
}

// A file name for a comparison: its product and objective, plain characters only.
std::string comparison_file_name(const CampaignComparison& c, std::size_t index) {
    std::string name = fmt::format("{:03}-{}-{}", index + 1, std::filesystem::path(c.product).stem().string(), c.objective);
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.') ch = '_';
    return name + ".json";
}

json without_history(json comparison) {
    for (auto& run : comparison["runs"]) run.erase("history");
    return comparison;
}

int merge(const CampaignArgs& a, std::ostream& out) {
    const Campaign campaign = open_campaign(a.target, a.dir);
    const std::vector<CampaignComparison> merged = merge_campaign(campaign, a.partial);
    json all = {{"campaign", campaign.manifest.name}, {"comparisons", json::array()}};
    for (const auto& c : merged)
        all["comparisons"].push_back({{"product", c.product},
                                      {"objective", c.objective},
                                      {"missing_runs", c.missing},
                                      {"comparison", a.history ? c.comparison : without_history(c.comparison)}});
    if (!a.out_dir.empty()) {
        std::vector<NamedText> files;
        for (std::size_t k = 0; k < merged.size(); ++k)
            files.push_back({comparison_file_name(merged[k], k), merged[k].comparison.dump(2) + "\n"});
        write_file_set_atomic(a.out_dir, files);
        if (!a.json)
            out << fmt::format(
                "wrote {} comparison files (as `compare --json --history` writes them; each one a report's --compare) to {}\n",
                files.size(), a.out_dir);
    }
    write_json_output(a.out_file, all, a.json, out);
    if (a.json) {
        out << all.dump(2) << "\n";
        return exit_ok;
    }
    for (const auto& c : merged) {
        out << fmt::format("\n== {} · objective {}{} ==\n", c.product, c.objective,
                           c.missing ? fmt::format(" · {} runs missing", c.missing) : "");
        out << c.text;
    }
    return exit_ok;
}

int submit(const CampaignArgs& a, std::ostream& out) {
    if (!a.slurm) throw UsageError("campaign submit needs a scheduler: --slurm (the only one asmplan submits to)");
    const Campaign campaign = open_campaign(a.target, a.dir);
    SlurmSubmission s = a.submission;
    s.runs_per_task = a.runs_per_task;
    const SlurmOutcome o = submit_campaign_to_slurm(campaign, s, this_program());
    if (o.runs == 0) {
        out << "nothing to submit: every run is done or running\n";
        return exit_ok;
    }
    out << fmt::format("{} runs in {} array tasks of at most {} runs; script {}\n", o.runs, o.tasks, s.runs_per_task, o.script);
    out << (s.dry_run ? std::string("dry run: not submitted\n") : fmt::format("submitted: Slurm job {}\n", o.job_id));
    return exit_ok;
}

int run_one(const CampaignArgs& a, std::ostream& out) {
    std::string dir = a.dir;
    if (dir.empty()) {
        const char* from_env = std::getenv("ASMPLAN_CAMPAIGN_DIR");
        if (!from_env || !*from_env) throw UsageError("campaign run-one: give --dir (or ASMPLAN_CAMPAIGN_DIR)");
        dir = from_env;
    }
    const Campaign campaign = load_campaign(dir);
    for (const auto& id : a.run_ids) {
        const bool ran = execute_run(campaign, find_run(campaign, id));
        out << fmt::format("{} {}\n", id, ran ? "done" : "skipped (done or running elsewhere)");
    }
    return exit_ok;
}

int run_task(const CampaignArgs& a, std::ostream& out) {
    const Campaign campaign = load_campaign(a.dir);
    const int ran = run_campaign_task(campaign, a.list, a.index, a.runs_per_task);
    out << fmt::format("array task {}: made {} runs\n", a.index, ran);
    return exit_ok;
}

}  // namespace

void add_campaign_command(CLI::App& app, CommandTable& table, Context& context) {
    auto a = std::make_shared<CampaignArgs>();
    auto* cmd = app.add_subcommand("campaign",
                                   "Benchmark campaigns that survive kill and resume: run here, with GNU parallel, or on Slurm");
    cmd->require_subcommand(1);
    cmd->footer(
        "A campaign is a manifest (docs/campaigns.md) and a folder of results, one file per run.\n"
        "Example: asmplan campaign run study.json --threads 2 && asmplan campaign merge study.campaign");
    auto target = [&](CLI::App* sub) {
        sub->add_option("CAMPAIGN", a->target, "the manifest (JSON), or the campaign folder it made")->required();
        sub->add_option("--dir", a->dir,
                        "with a manifest: the campaign folder (default: MANIFEST's name + .campaign, beside it)");
    };
    auto* run_cmd = cmd->add_subcommand("run", "Make every missing run: on threads here, or through GNU parallel");
    target(run_cmd);
    run_cmd->add_option("--executor", a->executor, "local (threads) or parallel (GNU parallel)")->capture_default_str();
    run_cmd->add_option("--threads", a->threads, "local: runs at once")->capture_default_str()->check(CLI::Range(1, max_threads));
    run_cmd->add_option("--jobs", a->jobs, "parallel: jobs at once")->capture_default_str()->check(CLI::Range(1, max_threads));
    run_cmd->footer(
        "Runs that another process is making are left to it; the last line counts what remains.\n"
        "Example: asmplan campaign run study.json --threads 2");
    table.add(run_cmd, [a, &context] { return run(*a, context); });

    auto* status_cmd = cmd->add_subcommand("status", "Count done, running and missing runs");
    target(status_cmd);
    status_cmd->add_flag("--json", a->json, "machine-readable output");
    status_cmd->footer("Example: asmplan campaign status study.campaign");
    table.add(status_cmd, [a, &context] { return status(*a, context.out); });

    auto* merge_cmd = cmd->add_subcommand("merge", "The tables and tests of `compare` for each product and objective");
    target(merge_cmd);
    merge_cmd->add_flag("--partial", a->partial, "merge the runs that are done, saying how many are missing");
    merge_cmd->add_flag("--json", a->json, "machine-readable output");
    merge_cmd->add_flag("--history", a->history, "include convergence histories in --json output");
    merge_cmd->add_option("--out,-o", a->out_file, "also write the JSON to this file (atomically)");
    merge_cmd->add_option("--out-dir", a->out_dir,
                          "write each comparison as `compare --json --history` does, for `asmplan report --compare`");
    merge_cmd->footer("Example: asmplan campaign merge study.campaign --out-dir study-tables");
    table.add(merge_cmd, [a, &context] { return merge(*a, context.out); });

    auto* submit_cmd = cmd->add_subcommand("submit", "Submit the missing runs as a Slurm job array");
    target(submit_cmd);
    submit_cmd->add_flag("--slurm", a->slurm, "submit with sbatch (required: the scheduler)");
    submit_cmd->add_option("--runs-per-task", a->runs_per_task, "runs one array task makes")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    submit_cmd->add_option("--max-running", a->submission.max_running, "at most this many array tasks at once (0: no limit)")
        ->check(CLI::Range(0, 100000));
    submit_cmd
        ->add_option("--seconds-per-run", a->submission.seconds_per_run,
                     "the time limit's share of one run (default: 1.5 x the run's limit + 30 s, 600 s without one)")
        ->check(seconds_validator());
    submit_cmd->add_option("--partition", a->submission.partition, "Slurm partition");
    submit_cmd->add_option("--account", a->submission.account, "Slurm account");
    submit_cmd->add_option("--memory", a->submission.memory_mb, "memory per run, MB (--mem-per-cpu)")
        ->check(CLI::Range(0, 1 << 24));
    submit_cmd->add_flag("--dry-run", a->submission.dry_run, "write the script and the run list, do not submit");
    submit_cmd->footer(
        "Submit again after a task failed or was cancelled: only the missing runs go.\n"
        "Example: asmplan campaign submit study.json --slurm --runs-per-task 10 --partition short");
    table.add(submit_cmd, [a, &context] { return submit(*a, context.out); });

    auto* one = cmd->add_subcommand("run-one", "Make the runs named (what GNU parallel's jobs run)");
    one->add_option("RUN", a->run_ids, "run ids")->required();
    one->add_option("--dir", a->dir, "the campaign folder (default: $ASMPLAN_CAMPAIGN_DIR)");
    one->footer("Example: asmplan campaign run-one 3f2a9c0d1e4b5a6f --dir study.campaign");
    table.add(one, [a, &context] { return run_one(*a, context.out); });

    auto* task = cmd->add_subcommand("run-task", "Make the runs of one Slurm array task (what the job script runs)");
    task->add_option("--dir", a->dir, "the campaign folder")->required();
    task->add_option("--list", a->list, "the submission's run list")->required();
    task->add_option("--index", a->index, "the array task's index")->required()->check(CLI::Range(0, INT_MAX));
    task->add_option("--runs-per-task", a->runs_per_task, "runs per array task")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    task->footer(
        "Example: asmplan campaign run-task --dir study.campaign --list study.campaign/slurm/submission-1/runs.txt --index 0");
    table.add(task, [a, &context] { return run_task(*a, context.out); });
}

}  // namespace asmplan::cli
