// SPDX-License-Identifier: Apache-2.0
// A campaign's runs carried out by other programs (docs/campaigns.md): GNU parallel on this
// machine, or a Slurm job array on a cluster. asmplan writes the list of missing runs and lets
// the other program distribute them; each job is `asmplan campaign run-one` or `run-task`, which
// claim, run and write results exactly as the local executor does (planning/campaign.hpp), so
// a job killed at any moment loses only the run it was making, and the next submission makes
// only what is missing.
#pragma once

#include <set>
#include <string>

#include "planning/campaign.hpp"

namespace asmplan {

/// GNU parallel (Debian package `parallel`) running `jobs` jobs at once, each making up to 50
/// runs. GNU parallel starts
/// each job through a shell, by its design: the command it is given is therefore only the path
/// of asmplan (checked to be plain: letters, digits, / . _ + -), fixed words and run ids (hex);
/// the campaign's folder reaches the jobs in the environment (ASMPLAN_CAMPAIGN_DIR), never in a
/// command line. Returns the number of runs it had to make; throws IoError when parallel is
/// missing or fails.
int run_campaign_with_gnu_parallel(const Campaign& campaign, int jobs, const std::string& asmplan_program);

struct SlurmSubmission {
    int runs_per_task = 1;       ///< runs one array task makes, one after another
    int max_running = 0;         ///< at most this many array tasks at once (the %N of --array); 0: no limit
    double seconds_per_run = 0;  ///< the time limit's share of one run; 0: 1.5 x the run's own limit + 30 s
    std::string partition, account;
    int memory_mb = 0;     ///< --mem-per-cpu; 0: the cluster's default
    bool dry_run = false;  ///< write the script, do not submit
};

struct SlurmOutcome {
    int runs = 0, tasks = 0;
    std::string script, run_list, job_id;  ///< job_id is empty on a dry run
    std::vector<std::string> sbatch;       ///< the command submitted
};

/// Writes DIR/slurm/submission-N/{runs.txt,job.sh} for the runs that are missing (neither done
/// nor claimed by a live process) and submits job.sh with sbatch as a job array (no shell: the
/// options are sbatch's arguments; the script's one command line quotes every path). Nothing to
/// submit is an outcome with runs = 0.
SlurmOutcome submit_campaign_to_slurm(const Campaign& campaign, const SlurmSubmission& submission,
                                      const std::string& asmplan_program);

/// The runs of the campaign's submissions whose array tasks Slurm still has pending or running
/// (squeue), which are not to be submitted again; empty without squeue or submissions.
std::set<std::string> slurm_queued_runs(const std::string& campaign_dir);

/// The runs of one array task: lines index * count .. index * count + count - 1 of a run list.
int run_campaign_task(const Campaign& campaign, const std::string& run_list, int index, int count);

/// A string as one word of a POSIX shell command: single-quoted, a single quote written '\''.
/// Control characters (a line break would end the command) are refused with an IoError naming
/// `what`.
std::string shell_word(const std::string& text, const std::string& what);

}  // namespace asmplan
