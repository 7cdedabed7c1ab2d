#!/usr/bin/env python3
"""Every scenario of the test suite with two backends (issue 10; docs/performance.md).

Solves each case cold at every alpha of ALPHAS with the real command line, once per backend,
one process per solve and at most JOBS (2) at a time:

    stsopt solve CASE --alpha A --backend B --out DIR --time-limit T --no-verify --no-figures

and writes OUT/report.md and OUT/report.csv: per case and alpha each backend's status,
objective, IPOPT iterations and whole-process CPU time (wall time in the CSV), and the relative
objective difference.
The cases: the built-in scenarios as built in, the paper's spatial phase (N 100, d 1), both
phase kinds on the graded grid, and the scenario files of scenarios/ and tests/data/.
Flagged (and the script exits 1): a case the reference backend (ipopt-mumps) converges and the
candidate does not, and a relative objective difference above TOLERANCE (1e-6) where both converge.
"""
import argparse
import concurrent.futures
import csv
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

TOLERANCE = 1e-6


def cases(root):
    """(name, arguments) of every case: what follows `stsopt solve`."""
    out = [
        ("paper", ["paper"]),
        ("paper spatial", ["paper", "--phases", "spatial"]),
        ("paper spatial graded", ["paper", "--phases", "spatial", "--grid", "graded"]),
        ("paper timed_ends graded", ["paper", "--phases", "timed_ends", "--grid", "graded"]),
        ("post-panamax-discharge", ["post-panamax-discharge"]),
        ("megamax-load", ["megamax-load"]),
    ]
    for pattern in ("scenarios/*.json", "tests/data/*.json"):
        for path in sorted(glob.glob(os.path.join(root, pattern))):
            with open(path, encoding="utf-8") as f:
                text = json.load(f)
            if "start" not in text:
                continue  # a bay file, not one move
            out.append((os.path.relpath(path, root), [path]))
    return out


def solve(stsopt, arguments, alpha, backend, out, time_limit):
    """status, objective, iterations, wall and CPU time [s] of one solve (None where nothing
    was written)."""
    shutil.rmtree(out, ignore_errors=True)
    command = [stsopt, "solve", *arguments, "--alpha", str(alpha), "--backend", backend,
               "--out", out, "--time-limit", str(time_limit), "--no-verify", "--no-figures",
               "--quiet"]
    start = time.monotonic()
    with tempfile.TemporaryFile(mode="w+") as stderr:
        process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=stderr, text=True)
        _, status, usage = os.wait4(process.pid, 0)  # this child's own CPU time
        process.returncode = os.waitstatus_to_exitcode(status)
        stderr.seek(0)
        error_text = stderr.read()
    wall = time.monotonic() - start
    result = {"exit": process.returncode, "wall": wall, "cpu": usage.ru_utime + usage.ru_stime,
              "status": None, "objective": None, "iterations": None}
    try:
        with open(os.path.join(out, "solution.json"), encoding="utf-8") as f:
            solution = json.load(f)
        result.update(status=solution["status"], objective=solution["objective"],
                      iterations=solution["iterations"])
    except (OSError, ValueError, KeyError):
        words = error_text.split("the solve did not converge: ")
        result["status"] = words[1].split()[0] if len(words) > 1 else "exit %d" % process.returncode
    shutil.rmtree(out, ignore_errors=True)
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stsopt", required=True)
    parser.add_argument("--root", default=".", help="the source tree (scenarios/, tests/data/)")
    parser.add_argument("--alphas", default="0.01,0.5,0.99")
    parser.add_argument("--reference", default="ipopt-mumps")
    parser.add_argument("--candidate", default="ipopt-stage")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--time-limit", type=float, default=600.0)
    parser.add_argument("--out", default="results/backend-comparison")
    args = parser.parse_args()
    alphas = [float(a) for a in args.alphas.split(",")]
    os.makedirs(args.out, exist_ok=True)
    work = os.path.join(args.out, "runs")

    jobs = []
    for name, arguments in cases(args.root):
        for alpha in alphas:
            for backend in (args.reference, args.candidate):
                jobs.append((name, arguments, alpha, backend))
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(solve, args.stsopt, arguments, alpha, backend,
                               os.path.join(work, "%d" % i), args.time_limit):
                   (name, alpha, backend)
                   for i, (name, arguments, alpha, backend) in enumerate(jobs)}
        for future in concurrent.futures.as_completed(futures):
            key = futures[future]
            results[key] = future.result()
            r = results[key]
            print("%-45s alpha %-5g %-12s %-16s %s it, %.1f s wall, %.1f s CPU" % (
                key[0], key[1], key[2], r["status"], r["iterations"], r["wall"], r["cpu"]),
                flush=True)
    shutil.rmtree(work, ignore_errors=True)

    rows, flagged = [], []
    for name, _ in cases(args.root):
        for alpha in alphas:
            ref = results[(name, alpha, args.reference)]
            cand = results[(name, alpha, args.candidate)]
            both = ref["status"] == "converged" and cand["status"] == "converged"
            relative = (abs(cand["objective"] - ref["objective"]) / abs(ref["objective"])
                        if both else None)
            verdict = "ok"
            if ref["status"] == "converged" and cand["status"] != "converged":
                verdict = "FAILS where %s converges" % args.reference
            elif relative is not None and relative > TOLERANCE:
                verdict = "OBJECTIVE DIFFERS"
            elif ref["status"] != "converged":
                verdict = "%s did not converge" % args.reference
            if verdict.isupper() or verdict.startswith("FAILS"):
                flagged.append((name, alpha, verdict))
            rows.append((name, alpha, ref, cand, relative, verdict))

    with open(os.path.join(args.out, "report.csv"), "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        columns = ("status", "objective", "iterations", "wall_s", "cpu_s")
        writer.writerow(["case", "alpha"] + ["%s_%s" % (b, k) for b in ("reference", "candidate")
                                             for k in columns] + ["relative", "verdict"])
        for name, alpha, ref, cand, relative, verdict in rows:
            writer.writerow([name, alpha] + [r[k] for r in (ref, cand)
                                             for k in ("status", "objective", "iterations",
                                                       "wall", "cpu")] + [relative, verdict])

    def cell(r):
        if r["status"] != "converged":
            return "%s, %.1f s CPU" % (r["status"], r["cpu"])
        return "%d it, %.2f s CPU" % (r["iterations"], r["cpu"])

    lines = ["# %s against %s, cold solves (bench/backend_comparison.py)" % (
        args.candidate, args.reference), "",
        "| case | alpha | %s | %s | objective (%s) | relative difference | |" % (
            args.reference, args.candidate, args.reference),
        "| --- | --- | --- | --- | --- | --- | --- |"]
    for name, alpha, ref, cand, relative, verdict in rows:
        objective = "%.9g" % ref["objective"] if ref["objective"] is not None else "-"
        lines.append("| %s | %g | %s | %s | %s | %s | %s |" % (
            name, alpha, cell(ref), cell(cand), objective,
            "%.1e" % relative if relative is not None else "-", verdict))
    ref_wall = sum(r[2]["cpu"] for r in rows if r[4] is not None)
    cand_wall = sum(r[3]["cpu"] for r in rows if r[4] is not None)
    lines += ["", "Both converged: %d of %d; whole-process CPU time summed over those: %s %.1f s, "
              "%s %.1f s (%.2fx)." % (sum(r[4] is not None for r in rows), len(rows),
                                     args.reference, ref_wall, args.candidate, cand_wall,
                                     cand_wall / ref_wall if ref_wall else 0.0)]
    lines += ["Flagged: %d" % len(flagged)] + ["- %s, alpha %g: %s" % f for f in flagged]
    with open(os.path.join(args.out, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 1 if flagged else 0


if __name__ == "__main__":
    sys.exit(main())
