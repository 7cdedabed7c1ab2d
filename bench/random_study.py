#!/usr/bin/env python3
"""The random-scenario study (issue 11, item 4; README "Robustness checks").

Writes COUNT random scenarios (seeds SEED.., tests/random_scenarios.h) as files, solves each at
every alpha of ALPHAS cold with the real command line, one process per solve and at most JOBS (2)
at a time:

    stsopt solve FILE --alpha A --out DIR --time-limit T --no-figures

and writes OUT/report.md and OUT/report.csv: how many converge and are verified, iterations and
whole-process wall time as percentiles, and every failure with IPOPT's status, stsopt's
diagnosis and the exit code. Flagged (and the script exits 1): an exit code the README's
exit-code table does not list, a crash (a signal), a hang (still running HANG_GRACE s past
--time-limit: killed), an exit 2 (the generator made a scenario stsopt refuses), a failure
without a diagnosis, and fewer than 98 % converged.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time

HANG_GRACE = 120.0  # [s] beyond --time-limit: set-up, the replay and writing, on a loaded machine
TARGET = 0.98
NOT_CONVERGED = re.compile(
    r"the solve did not converge: (\S+) \(IPOPT status (\S+)\) after (\d+) iterations")
DIAGNOSIS = re.compile(r"^stsopt: diagnosis: (.*)$", re.M)


def documented_exit_codes(readme):
    """The codes of the README's exit-code table (the one after 'Exit codes (`solve`')."""
    with open(readme, encoding="utf-8") as f:
        text = f.read()
    start = text.index("Exit codes (`solve`")
    table = text[start:text.index("\n\n## ", start)]
    return {int(code) for code in re.findall(r"^\| `(\d+)` \|", table, re.M)}


def percentiles(values):
    """p50, p90, p99 and max, nearest-rank; None when empty."""
    if not values:
        return None
    ordered = sorted(values)

    def rank(p):
        return ordered[max(0, math.ceil(p / 100.0 * len(ordered)) - 1)]
    return rank(50), rank(90), rank(99), ordered[-1]


def features(scenario):
    s = scenario
    lift = s["start"].get("lift", 0) > 0 or s["end"].get("lower", 0) > 0
    parts = [
        "real" if s["rail_height"] > 10 else "lab",
        s.get("discretization", {}).get("phases", "timed_ends"),
        "toward -x" if s["end"]["x"] < s["start"]["x"] else "toward +x",
        "%d stacks" % len(s["stacks"]),
    ]
    if "container" in s:
        parts.append("container %.3g m" % s["container"]["width"])
    if lift:
        parts.append("lift/lower")
    if s["limits"].get("clearance", 0) > 0:
        parts.append("clearance %.3g m" % s["limits"]["clearance"])
    for key in ("trolley_speed", "hoist_speed"):
        if key in s["limits"]:
            parts.append(key)
    return ", ".join(parts)


def solve(stsopt, case, time_limit, out_dir):
    """One cold solve as its own process; returns the row of the report."""
    solve_dir = os.path.join(out_dir, "solves", "%s-alpha-%s" % (case["name"], case["alpha"]))
    command = [stsopt, "solve", case["file"], "--alpha", case["alpha"], "--out", solve_dir,
               "--time-limit", str(time_limit), "--no-figures", "--quiet"]
    began = time.monotonic()
    # Its own process group, so that a hang is ended with all it started.
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, start_new_session=True)
    hang = False
    try:
        stdout, stderr = process.communicate(timeout=time_limit + HANG_GRACE)
    except subprocess.TimeoutExpired:
        hang = True
        os.killpg(process.pid, signal.SIGKILL)
        stdout, stderr = process.communicate()
    wall = time.monotonic() - began
    row = dict(case)
    row.update(exit_code=process.returncode, process_wall_s="%.3f" % wall, hang=hang,
               status="", ipopt_status="", iterations="", solve_wall_s="", diagnosis="",
               retried=False,
               command=" ".join(command))
    if process.returncode in (0, 4):
        with open(os.path.join(solve_dir, "solution.json"), encoding="utf-8") as f:
            solution = json.load(f)
        row.update(status=solution["status"], ipopt_status=solution["solver_status"],
                   iterations=solution["iterations"],
                   solve_wall_s="%.3f" % solution["timing"]["wall_s"],
                   retried="retried cold" in solution["message"])
        if process.returncode == 4:
            lines = [l for l in stderr.splitlines() if "NOT verified" in l]
            row["diagnosis"] = lines[0].replace("stsopt: ", "", 1) if lines else ""
        shutil.rmtree(solve_dir, ignore_errors=True)  # the numbers are in the report
    else:
        match = NOT_CONVERGED.search(stderr)
        if match:
            row.update(status=match.group(1), ipopt_status=match.group(2),
                       iterations=int(match.group(3)))
        diagnosis = DIAGNOSIS.search(stderr)
        row["diagnosis"] = (diagnosis.group(1) if diagnosis
                            else " ".join(stderr.strip().splitlines()[-3:]))
        row["retried"] = "retried cold" in row["diagnosis"]
    return row


def outcome(row, documented):
    code = row["exit_code"]
    if row["hang"]:
        return "HANG"
    if code < 0:
        return "CRASH (signal %d)" % -code
    if code not in documented:
        return "UNDOCUMENTED EXIT %d" % code
    return {0: "verified", 2: "refused (exit 2)", 3: "not converged", 4: "not verified",
            5: "output failed"}.get(code, "exit %d" % code)


def table(rows, columns):
    lines = ["| " + " | ".join(columns) + " |", "|" + " --- |" * len(columns)]
    for r in rows:
        lines.append("| " + " | ".join(str(r[c]).replace("|", "/") for c in columns) + " |")
    return "\n".join(lines)


def report(rows, args, documented, elapsed):
    total = len(rows)
    converged = [r for r in rows if r["exit_code"] in (0, 4) and not r["hang"]]
    verified = [r for r in rows if r["exit_code"] == 0 and not r["hang"]]
    failures = [r for r in rows if r not in converged]
    flagged = [r for r in rows if r["outcome"] in ("HANG", "refused (exit 2)", "output failed")
               or r["outcome"].startswith(("CRASH", "UNDOCUMENTED"))
               or (r["exit_code"] == 3 and not r["diagnosis"].strip())]
    share = len(converged) / total if total else 0.0

    def stats(label, subset, key, unit):
        p = percentiles([float(r[key]) for r in subset if r[key] != ""])
        if p is None:
            return "| %s | - | - | - | - | 0 |" % label
        fmt = "%.0f" if unit == "" else "%.2f"
        return "| %s | %s | %d |" % (label, " | ".join(fmt % v for v in p),
                                     len([r for r in subset if r[key] != ""]))

    lines = [
        "# Random-scenario study",
        "",
        "`%s` (%s): %d scenarios (seeds %d..%d) x alphas %s = %d cold solves, each `stsopt solve "
        "FILE --alpha A --out DIR --time-limit %g --no-figures --quiet` in its own process, %d at "
        "a time; %.0f s in all." % (" ".join(sys.argv), time.strftime("%Y-%m-%d %H:%M"),
                                    args.count, args.seed, args.seed + args.count - 1,
                                    args.alphas, total, args.time_limit, args.jobs, elapsed),
        "",
        "- converged: **%d of %d (%.1f %%)**, target %.0f %%: %s" % (
            len(converged), total, 100 * share, 100 * TARGET,
            "met" if share >= TARGET else "NOT MET"),
        "- verified (exit 0): %d of %d; converged but not verified (exit 4): %d" % (
            len(verified), total, len(converged) - len(verified)),
        "- converged only after the automatic cold retry (solution.json's message says "
        "\"retried cold\"): %d" % len([r for r in converged if r["retried"]]),
        "- not converged (exit 3): %d; flagged (crash, hang, undocumented exit, exit 2, 5, a "
        "failure without a diagnosis): %d" % (
            len([r for r in rows if r["exit_code"] == 3]), len(flagged)),
        "- exit codes the README documents: %s" % ", ".join(str(c) for c in sorted(documented)),
        "",
        "Percentiles (nearest rank) of IPOPT iterations (both attempts when a cold start was "
        "retried) and of the whole process's wall time (set-up, solve, replay, writing; a "
        "loaded shared 2-core machine, %d solves at a time):" % args.jobs,
        "",
        "| | p50 | p90 | p99 | max | solves |",
        "| --- | --- | --- | --- | --- | --- |",
        stats("iterations, converged", converged, "iterations", ""),
        stats("iterations, all with a count", rows, "iterations", ""),
        stats("wall s, converged", converged, "process_wall_s", "s"),
        stats("wall s, all", rows, "process_wall_s", "s"),
        stats("wall s, lab scale", [r for r in rows if r["features"].startswith("lab")],
              "process_wall_s", "s"),
        stats("wall s, real scale", [r for r in rows if r["features"].startswith("real")],
              "process_wall_s", "s"),
        "",
        "## Failures (not converged, crashed, hung or refused)",
        "",
        table(failures, ["seed", "alpha", "outcome", "exit_code", "status", "ipopt_status",
                         "iterations", "process_wall_s", "features", "diagnosis"])
        if failures else "None.",
        "",
        "## Converged but not verified (exit 4)",
        "",
        table([r for r in converged if r["exit_code"] == 4],
              ["seed", "alpha", "iterations", "process_wall_s", "features", "diagnosis"])
        if len(converged) > len(verified) else "None.",
        "",
        "Reproduce one: `%s solve %s/scenarios/NAME.json --alpha A`." % (args.stsopt, args.out),
        "",
    ]
    return "\n".join(lines), flagged, share


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--stsopt", default="build/stsopt")
    parser.add_argument("--generator", default="build/bench/stsopt_random_scenarios")
    parser.add_argument("--readme", default="README.md")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--count", type=int, default=30)
    parser.add_argument("--alphas", default="0.5")
    parser.add_argument("--time-limit", type=float, default=120.0)
    parser.add_argument("--jobs", type=int, default=2, choices=[1, 2])
    parser.add_argument("--out", default="results/random-study")
    args = parser.parse_args()

    documented = documented_exit_codes(args.readme)
    scenario_dir = os.path.join(args.out, "scenarios")
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(scenario_dir)
    listing = subprocess.run([args.generator, str(args.seed), str(args.count), scenario_dir],
                             check=True, capture_output=True, text=True).stdout.split("\n")
    cases = []
    for line in filter(None, listing):
        seed, path = line.split(" ", 1)
        with open(path, encoding="utf-8") as f:
            scenario = json.load(f)
        for alpha in args.alphas.split(","):
            cases.append(dict(seed=int(seed), name=scenario["name"], file=path, alpha=alpha,
                              features=features(scenario)))

    began = time.monotonic()
    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(solve, args.stsopt, c, args.time_limit, args.out) for c in cases]
        for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
            row = future.result()
            row["outcome"] = outcome(row, documented)
            rows.append(row)
            print("[%d/%d] seed %d alpha %s: %s, %s iterations, %s s" % (
                done, len(cases), row["seed"], row["alpha"], row["outcome"], row["iterations"],
                row["process_wall_s"]), flush=True)
    rows.sort(key=lambda r: (r["seed"], float(r["alpha"])))
    elapsed = time.monotonic() - began

    columns = ["seed", "name", "alpha", "features", "outcome", "exit_code", "hang", "status",
               "ipopt_status", "retried", "iterations", "solve_wall_s", "process_wall_s", "diagnosis",
               "command"]
    with open(os.path.join(args.out, "report.csv"), "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    text, flagged, share = report(rows, args, documented, elapsed)
    with open(os.path.join(args.out, "report.md"), "w", encoding="utf-8") as f:
        f.write(text)
    print(text)
    print("wrote %s/report.md and %s/report.csv" % (args.out, args.out))
    return 1 if flagged or share < TARGET else 0


if __name__ == "__main__":
    sys.exit(main())
