#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Campaigns against the real programs (docs/campaigns.md), run by scripts/test-campaigns.sh:

1. kill -9 of the local executor at 10 random moments (seeded): after each, no result written
   before is rewritten (no run repeated), and the resumed campaign ends with exactly one result
   per run (none lost, none extra);
2. GNU parallel as the executor makes the same results;
3. with SLURM_CONF set, a real Slurm cluster: a campaign of at least 200 runs as a job array,
   one running array task cancelled with scancel, the resubmission making only the missing runs;
and each time the merged tables equal a local `compare` of the same seeds number for number.
"""
import hashlib
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ASMPLAN = sys.argv[1]
SOURCE = sys.argv[2]
PRODUCTS = [os.path.join(SOURCE, "data/products/motor_drive.json"),
            os.path.join(SOURCE, "data/products/fourteen_component.json")]
ALGORITHMS = ["ga", "sa", "cs"]
EVALUATIONS = 40000  # a run of about 20-50 ms
KILLED_EVALUATIONS = 60000  # with no generation or iteration limit: about 0.2 s a run, so ten kills fall inside
UNLIMITED = ["generations=1000000000", "cs.iterations=1000000000"]


def asmplan(*args, check=True):
    done = subprocess.run([ASMPLAN, *args], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise SystemExit(f"asmplan {' '.join(args)} exited {done.returncode}:\n{done.stdout}\n{done.stderr}")
    return done


def write_manifest(folder, name, runs, evaluations=EVALUATIONS, params=()):
    path = os.path.join(folder, name + ".json")
    with open(path, "w") as f:
        json.dump({"name": name, "products": PRODUCTS, "algorithms": ALGORITHMS, "runs": runs, "seed": 11,
                   "max_evaluations": evaluations, "params": list(params)}, f)
    return path


def results(campaign):
    """Each result file: (inode, digest of its bytes)."""
    folder = os.path.join(campaign, "results")
    out = {}
    for name in os.listdir(folder):
        path = os.path.join(folder, name)
        with open(path, "rb") as f:
            out[name] = (os.stat(path).st_ino, hashlib.sha256(f.read()).hexdigest())
    return out


def expect_unchanged(before, after, when):
    for name, identity in before.items():
        if after.get(name) != identity:
            raise SystemExit(f"{when}: the result {name} was {'lost' if name not in after else 'rewritten (a run repeated)'}")


def status(campaign):
    return json.loads(asmplan("campaign", "status", campaign, "--json").stdout)


def expect_complete(campaign):
    s = status(campaign)
    with open(os.path.join(campaign, "campaign.json")) as f:
        ids = {r["id"] for r in json.load(f)["runs"]}
    files = {name[:-len(".json")] for name in os.listdir(os.path.join(campaign, "results"))}
    if s["done"] != s["total"] or files != ids:
        raise SystemExit(f"{campaign}: {s}; {len(ids - files)} runs without a result, {len(files - ids)} results of no run")
    for name in os.listdir(os.path.join(campaign, "results")):
        with open(os.path.join(campaign, "results", name)) as f:
            if json.load(f)["id"] + ".json" != name:
                raise SystemExit(f"{name}: holds another run's result")
    if os.listdir(os.path.join(campaign, "claims")):
        raise SystemExit(f"{campaign}: claims left behind: {os.listdir(os.path.join(campaign, 'claims'))}")
    return s


def expect_merge_equals_compare(campaign, runs, evaluations=EVALUATIONS, params=()):
    merged = json.loads(asmplan("campaign", "merge", campaign, "--json").stdout)["comparisons"]
    assert len(merged) == len(PRODUCTS), merged
    for product, group in zip(PRODUCTS, merged):
        local = json.loads(asmplan("compare", product, "--algos", ",".join(ALGORITHMS), "--runs", str(runs), "--seed", "11",
                                   "--max-evaluations", str(evaluations), "--threads", "2", "--json",
                                   *[a for p in params for a in ("--param", p)]).stdout)
        got = group["comparison"]
        for field in ("global_best", "global_best_source", "significance"):
            assert got[field] == local[field], (product, field, got[field], local[field])
        for a, b in zip(got["summaries"], local["summaries"]):
            for field in ("algorithm", "best_value", "mean_average_value", "mean_best_value", "runs_optimal", "success_percent",
                          "runs_feasible", "mean_evaluations_to_best"):
                assert a[field] == b[field], (product, field, a[field], b[field])
        assert len(got["runs"]) == len(local["runs"])
        for a, b in zip(got["runs"], local["runs"]):
            for field in ("algorithm", "run", "seed", "sequence", "value", "evaluations", "evaluations_to_best"):
                assert a[field] == b[field], (product, field, a[field], b[field])


def kill_nine(work):
    runs = 20
    manifest = write_manifest(work, "killed", runs, KILLED_EVALUATIONS, UNLIMITED)
    campaign = os.path.join(work, "killed.campaign")
    rng = random.Random(2026)
    kills_mid_campaign = 0
    seen = {}
    for k in range(10):
        executor = subprocess.Popen([ASMPLAN, "campaign", "run", manifest, "--threads", "2", "--quiet"],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(rng.uniform(0.1, 0.5))
        executor.send_signal(signal.SIGKILL)
        executor.wait()
        if not os.path.isfile(os.path.join(campaign, "campaign.json")):
            print(f"kill -9 {k + 1}: before the campaign's folder was written")
            kills_mid_campaign += 1
            continue
        now = results(campaign)
        expect_unchanged(seen, now, f"kill {k + 1}")
        seen = now
        s = status(campaign)
        kills_mid_campaign += s["missing"] > 0
        print(f"kill -9 {k + 1}: {s['done']} of {s['total']} runs done, {s['missing']} missing")
    if kills_mid_campaign < 8:
        raise SystemExit(f"only {kills_mid_campaign} of the 10 kills came before the campaign ended: make the runs longer")
    asmplan("campaign", "run", manifest, "--threads", "2", "--quiet")
    expect_unchanged(seen, results(campaign), "the resumed run")
    s = expect_complete(campaign)
    print(f"resumed: {s['done']} of {s['total']} runs, 0 lost, 0 repeated")
    expect_merge_equals_compare(campaign, runs, KILLED_EVALUATIONS, UNLIMITED)
    print("merge after the kills = local compare")


def gnu_parallel(work):
    if shutil.which("parallel") is None:
        raise SystemExit("GNU parallel is missing (apt-get install parallel)")
    manifest = write_manifest(work, "parallel", 10)
    campaign = os.path.join(work, "parallel.campaign")
    asmplan("campaign", "run", manifest, "--executor", "parallel", "--jobs", "2")
    expect_complete(campaign)
    expect_merge_equals_compare(campaign, 10)
    print("GNU parallel: the same runs, merge = local compare")


def squeue(job):
    done = subprocess.run(["squeue", "-h", "-r", "-j", job, "-o", "%i %T"], capture_output=True, text=True)
    return [line.split() for line in done.stdout.splitlines() if line.strip()] if done.returncode == 0 else []


def wait_for_queue_to_empty(job, seconds=600):
    deadline = time.time() + seconds
    while squeue(job):
        if time.time() > deadline:
            raise SystemExit(f"Slurm job {job} still queued after {seconds} s")
        time.sleep(0.5)


def slurm(work):
    runs = 34  # 2 products x (1 exact + 3 algorithms x 34) = 206 runs
    # Runs of about 0.1 s (no generation limit), so an array task lasts about a second.
    manifest = write_manifest(work, "slurm", runs, EVALUATIONS, UNLIMITED)
    campaign = os.path.join(work, "slurm.campaign")
    submitted = asmplan("campaign", "submit", manifest, "--slurm", "--runs-per-task", "10").stdout
    job = submitted.strip().split()[-1]
    tasks = int(submitted.split(" array tasks")[0].split()[-1])
    total = status(campaign)["total"]
    assert total >= 200, total
    print(f"submitted {total} runs as Slurm job array {job} of {tasks} tasks")
    # The last task, watched from before it starts, is cancelled the moment it is seen running:
    # within a poll of its start, long before its runs are made.
    victim = f"{job}_{tasks - 1}"
    deadline = time.time() + 600
    while True:
        state = dict(squeue(job)).get(victim)
        if state == "RUNNING":
            break
        if state is None or time.time() > deadline:
            raise SystemExit(f"array task {victim} was not seen running (last seen: {state})")
        time.sleep(0.02)
    subprocess.run(["scancel", victim], check=True)
    print(f"scancel {victim}")
    wait_for_queue_to_empty(job)
    before = results(campaign)
    s = status(campaign)
    if s["missing"] == 0:
        raise SystemExit(f"the cancelled task {victim} had finished all its runs: nothing to resubmit")
    print(f"after the cancel: {s['done']} done, {s['missing']} missing")
    again = asmplan("campaign", "submit", campaign, "--slurm", "--runs-per-task", "10").stdout
    if not again.startswith(f"{s['missing']} runs in "):
        raise SystemExit(f"the resubmission was not the {s['missing']} missing runs: {again}")
    wait_for_queue_to_empty(again.strip().split()[-1])
    expect_unchanged(before, results(campaign), "the resubmission")
    expect_complete(campaign)
    nothing = asmplan("campaign", "submit", campaign, "--slurm").stdout
    assert nothing.startswith("nothing to submit"), nothing
    expect_merge_equals_compare(campaign, runs, EVALUATIONS, UNLIMITED)
    print(f"Slurm: {total} runs, the resubmission made only the {s['missing']} missing; merge = local compare")


def main():
    work = tempfile.mkdtemp(prefix="asmplan-campaigns-")
    try:
        kill_nine(work)
        gnu_parallel(work)
        if os.environ.get("SLURM_CONF"):
            slurm(work)
        else:
            print("SLURM_CONF is not set: the Slurm part is skipped (scripts/test-campaigns.sh starts a cluster)")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
