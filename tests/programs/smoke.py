#!/usr/bin/env python3
"""Smoke tests of the shipped programs: each example binary of examples/ and
each command of the `predgait` program as README.md shows them, run for real
on a tiny problem (a few mesh intervals, a few Ipopt iterations) in a fresh
folder of the build tree, checking what the program promises: its exit
status, the files it writes and what they hold.

    smoke.py CASE --build BUILD_DIR --source SOURCE_DIR --reference DEFAULT_REFERENCE_DIR

One case per ctest test (tests/programs/CMakeLists.txt: programs.CASE);
`smoke.py --list` prints the cases. Exit 0 passed, 1 failed, 77 skipped (the
reference data folder is absent: $PREDGAIT_REFERENCE_DATA, else DEFAULT).
The case's folder, BUILD_DIR/programs-test/CASE, is removed when it passes.
"""
import argparse
import csv
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import time

SKIP = 77
# A solve this short never converges: the programs' documented non-converged
# path (exit 1, results folder written with "converged": false).
INTERVALS, ITERATIONS = 3, 3
CASES = {}


class Failed(Exception):
    pass


class Skipped(Exception):
    pass


def case(name):
    def register(function):
        CASES[name] = function
        return function
    return register


def check(condition, message):
    if not condition:
        raise Failed(message)


class Context:
    def __init__(self, args, name):
        self.build, self.source = args.build, args.source
        self.reference_default = args.reference
        self.work = os.path.join(self.build, "programs-test", name)
        shutil.rmtree(self.work, ignore_errors=True)
        os.makedirs(self.work)
        self.env = dict(os.environ)
        self.runs = 0

    def path(self, *parts):
        return os.path.join(self.work, *parts)

    def program(self, name):
        """build/predgait, or build/examples/NAME."""
        return os.path.join(self.build, "predgait" if name == "predgait" else os.path.join("examples", name))

    def reference(self):
        """The reference data folder, or a skip saying it is absent."""
        folder = os.environ.get("PREDGAIT_REFERENCE_DATA") or self.reference_default
        if not os.path.isdir(folder):
            raise Skipped("reference data absent: no folder " + folder +
                          " (set PREDGAIT_REFERENCE_DATA to the folder holding opensim-2d-gait/ and predsim-falisse2022/)")
        self.env["PREDGAIT_REFERENCE_DATA"] = folder
        return folder

    def run(self, program, args, status, timeout=600):
        """Runs PROGRAM ARGS, prints its output, checks its exit status; returns its stdout."""
        self.runs += 1
        command = [self.program(program)] + [str(a) for a in args]
        print("$ " + " ".join(command), flush=True)
        start = time.time()
        try:
            p = subprocess.run(command, cwd=self.work, env=self.env, stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout,
                               universal_newlines=True)
        except subprocess.TimeoutExpired:
            raise Failed("%s did not finish within %d s" % (program, timeout))
        with open(self.path("run%d.log" % self.runs), "w") as log:
            log.write(p.stdout + p.stderr)
        tail = (p.stdout + p.stderr).splitlines()[-25:]
        print("\n".join("  | " + line for line in tail))
        print("  exit %d after %.1f s" % (p.returncode, time.time() - start), flush=True)
        check(p.returncode == status, "%s exited %d, expected %d; stderr:\n%s" % (program, p.returncode, status, p.stderr))
        self.stderr = p.stderr
        return p.stdout


def read(path):
    """PATH's text (an error if missing or empty; undecodable bytes replaced)."""
    check(os.path.isfile(path), "missing file " + path)
    check(os.path.getsize(path) > 0, "empty file " + path)
    with open(path, "rb") as f:
        return f.read().decode("utf-8", "replace")


def contains(path, *texts):
    text = read(path)
    for t in texts:
        check(t in text, "%s does not contain %r" % (path, t))
    return text


def read_json(path):
    try:
        return json.loads(read(path))
    except ValueError as e:
        raise Failed("%s is not JSON: %s" % (path, e))


def table(path, columns=()):
    """An OpenSim .sto/.mot table: its column names and rows (at least two),
    checked against its header's nRows and nColumns."""
    lines = read(path).splitlines()
    check("endheader" in lines, path + ": no endheader line")
    header = lines[:lines.index("endheader")]
    names = lines[lines.index("endheader") + 1].split("\t")
    rows = [line.split("\t") for line in lines[lines.index("endheader") + 2:] if line.strip()]
    declared = dict(h.split("=", 1) for h in header if "=" in h)
    check(int(declared.get("nRows", -1)) == len(rows), "%s: nRows %s but %d rows" % (path, declared.get("nRows"), len(rows)))
    check(int(declared.get("nColumns", -1)) == len(names), "%s: nColumns %s but %d names" % (path, declared.get("nColumns"), len(names)))
    check(len(rows) >= 2, path + ": fewer than two rows")
    check(all(len(r) == len(names) for r in rows), path + ": a row with the wrong number of values")
    check(names[0] == "time", path + ": first column is not time")
    for c in columns:
        check(c in names, "%s: no column %s (has %s)" % (path, c, ", ".join(names[:12])))
    return names, rows


def tiny_solve_options():
    return ["--intervals", INTERVALS, "--max-iter", ITERATIONS, "--threads", 1]


def results_folder(folder, iterations=None, **expected):
    """A gait results folder (docs/results-folder.md): every output present
    and non-empty, summary.json saying what was solved and how it ended."""
    s = read_json(os.path.join(folder, "summary.json"))
    for key in ("model", "status", "converged", "interrupted", "iterations", "objective", "objective_terms",
                "mesh_intervals", "scheme", "muscle_model", "target_speed", "speed", "stride_length",
                "duty_factor", "peak_vertical_grf_bw", "goals"):
        check(key in s, "summary.json has no key " + key)
    check(s["converged"] is False, "summary.json: converged is %r after a capped solve" % s["converged"])
    check(s["interrupted"] is False, "summary.json: interrupted")
    if iterations is not None:
        check(s["iterations"] == iterations, "summary.json: %r iterations, expected %d" % (s["iterations"], iterations))
    for key, value in expected.items():
        check(s.get(key) == value, "summary.json: %s is %r, expected %r" % (key, s.get(key), value))
    check(os.path.isfile(os.path.join(folder, ".predgait-results")), folder + " is not marked a results folder")
    check(not os.path.exists(folder + ".unconverged"), folder + ".unconverged written beside a folder with no converged result")
    for f in ("muscles.sto", "speeds.sto", "contact_forces.sto", "half_cycle.sto", "solver_state.bin",
              "grf.svg", "joint_angles.svg", "csv/coordinates.csv"):
        read(os.path.join(folder, f))
    table(os.path.join(folder, "coordinates.mot"))
    table(os.path.join(folder, "ground_reactions.mot"))
    contains(os.path.join(folder, "model.urdf"), "<robot", s["model"])
    contains(os.path.join(folder, "view.html"), "<html", "</html>")
    contains(os.path.join(folder, "grf.svg"), "<svg")
    return s


# ------------------------------------------------------------ example programs
# The examples built on support/predgait_support/example_command (one solve):
# their defaults, checked in --help and summary.json, and options of README's
# "Every example takes ..." that the test passes on top of the tiny solve.
SOLVE_EXAMPLES = {
    "tinamou_run": dict(speed=2.62, intervals=50, muscles="hill"),
    "tinamou_walk": dict(speed=0.39, intervals=50, muscles="hill", options=["--scheme", "trapezoidal"],
                         summary=dict(scheme="trapezoidal")),
    "tinamou_run_simple": dict(speed=2.62, intervals=50, muscles="simple"),
    "coelophysis_run": dict(speed=5.7, intervals=50, muscles="simple", options=["--variant", "cranial-com"],
                            help=["--variant NAME", "cranial-com", "caudal-com", "distal-tail-joints"]),
    "planar_walker_walk": dict(speed=1.2, intervals=25, muscles="hill", options=["--muscle-model", "simple"],
                               summary=dict(muscle_model="simple")),
    "biped3d_walk": dict(speed=1.2, intervals=25, muscles="hill"),
    "biped3d_run": dict(speed=3.0, intervals=25, muscles="hill", options=["--speed", 2.5, "--tol", "1e-3"],
                        summary=dict(target_speed=2.5)),
    "opensim_2d_walk": dict(speed=1.2, intervals=50, muscles="hill", reference=True),
}


def solve_example(ctx, name, speed, intervals, muscles, options=(), summary=None, help=(), reference=False):
    if reference:
        ctx.reference()
    usage = ctx.run(name, ["--help"], 0)
    for text in ["usage: " + name, "(default %g)" % speed, "(default %d)" % intervals, "(default %s)" % muscles,
                 "--out DIR", "--speed V", "--intervals N", "--muscle-model M", "--guess FILE", "--max-iter N",
                 "--tol X", "--ipopt NAME=VALUE"] + list(help):
        check(text in usage, "%s --help does not say %r:\n%s" % (name, text, usage))
    out = ctx.path("out")
    stdout = ctx.run(name, ["--out", out] + tiny_solve_options() + list(options), 1)
    check(name + ": did not converge" in stdout and "results in " + out + "/" in stdout,
          "no 'did not converge ... results in OUT/' report; stderr:\n" + ctx.stderr)
    expected = dict(target_speed=speed, muscle_model=muscles, mesh_intervals=INTERVALS, scheme="radau3")
    expected.update(summary or {})
    s = results_folder(out, iterations=ITERATIONS, **expected)
    if "--variant" in options:
        check(s.get("model_edits"), "summary.json names no model edits of the variant")
    return out


def solve_example_case(name):
    @case("example_" + name)
    def run(ctx):
        solve_example(ctx, name, **SOLVE_EXAMPLES[name])


for _name in SOLVE_EXAMPLES:
    if _name != "planar_walker_walk":
        solve_example_case(_name)


@case("example_planar_walker_walk")
def planar_walker_walk(ctx):
    out = solve_example(ctx, "planar_walker_walk", **SOLVE_EXAMPLES["planar_walker_walk"])
    # A warm start from the last iterate (--guess), Ipopt options by name
    # (--ipopt), and a second run into the same folder: no converged result
    # there, so it is replaced.
    ctx.run("planar_walker_walk", ["--out", out, "--intervals", INTERVALS, "--threads", 1, "--muscle-model", "simple",
                                   "--guess", os.path.join(out, "half_cycle.sto"), "--ipopt", "max_iter=2"], 1)
    results_folder(out, iterations=2, muscle_model="simple")
    ctx.run("planar_walker_walk", ["--out", out, "--intervals", 1], 2)
    check("--intervals" in ctx.stderr, "a mesh of 1 interval refused without naming --intervals")
    # Converged (exit 0; about 200 iterations on 4 intervals), then a
    # non-converged run beside it goes to DIR.unconverged, unless --overwrite.
    done = ctx.path("converged")
    stdout = ctx.run("planar_walker_walk", ["--out", done, "--intervals", 4, "--threads", 1, "--quiet"], 0)
    check("planar_walker_walk: converged (Solve_Succeeded)" in stdout, "no 'converged' report")
    s = read_json(os.path.join(done, "summary.json"))
    check(s["converged"] is True and s["status"] == "Solve_Succeeded", "summary.json: %r, %r" % (s["converged"], s["status"]))
    check(abs(s["speed"] - 1.2) < 1e-3, "converged at %g m/s, not the target 1.2" % s["speed"])
    ctx.run("planar_walker_walk", ["--out", done, "--intervals", 4, "--threads", 1, "--max-iter", 1], 1)
    check(read_json(os.path.join(done, "summary.json"))["converged"] is True, "a converged result was replaced")
    check(read_json(os.path.join(done + ".unconverged", "summary.json"))["converged"] is False, "no DIR.unconverged")
    ctx.run("planar_walker_walk", ["--out", done, "--intervals", 4, "--threads", 1, "--max-iter", 1, "--overwrite"], 1)
    check(read_json(os.path.join(done, "summary.json"))["converged"] is False, "--overwrite did not replace DIR")


# The maximum-speed searches (support's SpeedLadderCommand): one rung
# (--limit at the start speed), solved by the predgait program as a study.
def speed_ladder(ctx, name, start, help=()):
    usage = ctx.run(name, ["--help"], 0)
    for text in ["usage: " + name, "(default %g" % start, "--out DIR", "--start V", "--step V", "--limit V",
                 "--intervals N", "--max-iter N", "--guess FILE"] + list(help):
        check(text in usage, "%s --help does not say %r:\n%s" % (name, text, usage))
    out = ctx.path("out")
    ctx.run(name, ["--out", out, "--limit", start] + tiny_solve_options(), 0)
    rung = "speed_%g" % start
    results = read_json(os.path.join(out, "results.json"))
    check([r["name"] for r in results["runs"]] == [rung], "results.json runs: %r" % results["runs"])
    run = results["runs"][0]
    check(run["status"] == "not_converged" and run["iterations"] == ITERATIONS, "results.json run: %r" % run)
    answer = results.get("answer", {})
    check(answer.get("key") == "speed" and answer.get("answer") is None and answer.get("complete") is True,
          "results.json answer: %r" % answer)
    with open(os.path.join(out, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == 1 and rows[0]["name"] == rung and rows[0]["status"] == "not_converged", "results.csv: %r" % rows)
    contains(os.path.join(out, "plot.svg"), "<svg")
    read(os.path.join(out, "logs", rung + ".log"))
    return results_folder(os.path.join(out, "runs", rung), iterations=ITERATIONS, target_speed=start,
                          mesh_intervals=INTERVALS)


@case("example_tinamou_max_speed")
def tinamou_max_speed(ctx):
    speed_ladder(ctx, "tinamou_max_speed", 2.62)


@case("example_coelophysis_max_speed")
def coelophysis_max_speed(ctx):
    s = speed_ladder(ctx, "coelophysis_max_speed", 5.7, help=["--variant NAME", "distal-tail-joints"])
    check(s["muscle_model"] == "simple", "coelophysis_max_speed solved with %s MTUs" % s["muscle_model"])


@case("example_planar_walker_drop")
def planar_walker_drop(ctx):
    usage = ctx.run("planar_walker_drop", ["--help"], 0)
    for text in ["usage: planar_walker_drop", "--out DIR", "--duration S", "--drop-height M", "--model FILE"]:
        check(text in usage, "--help does not say %r" % text)
    out = ctx.path("out")
    stdout = ctx.run("planar_walker_drop", ["--out", out, "--duration", 0.1, "--drop-height", 0.05], 0)
    check("peak vertical ground force" in stdout and "results in " + out in stdout, "no report of the drop")
    names, rows = table(os.path.join(out, "coordinates.mot"), ["pelvis_ty"])
    check(abs(float(rows[-1][0]) - 0.1) < 1e-6, "coordinates.mot ends at t = %s, not 0.1" % rows[-1][0])
    height = [float(r[names.index("pelvis_ty")]) for r in rows]
    check(height[-1] < height[0] - 0.01, "the pelvis did not fall: %g m -> %g m" % (height[0], height[-1]))
    table(os.path.join(out, "speeds.sto"))
    table(os.path.join(out, "contact_forces.sto"))
    read(os.path.join(out, "coordinates.csv"))
    read(os.path.join(out, "contact_forces.csv"))
    check(os.path.isfile(os.path.join(out, ".predgait-results")), "the folder is not marked a results folder")
    ctx.run("planar_walker_drop", ["--out", out, "--duration", -1], 2)


# ------------------------------------------------------------ predgait COMMAND
def model(ctx, relative):
    return os.path.join(ctx.source, "models", relative)


def info_json(ctx, model_file, *extra):
    return json.loads(ctx.run("predgait", ["info", model_file, "--json"] + list(extra), 0))


@case("predgait_info")
def predgait_info(ctx):
    text = ctx.run("predgait", ["info", model(ctx, "planar_walker/planar_walker.urdf")], 0)
    check("pelvis_ty" in text, "info does not list the coordinate pelvis_ty")
    # The tinamou of README's Quick start: 18 degrees of freedom, 72 MTUs.
    tinamou = info_json(ctx, model(ctx, "tinamou/tinamou.urdf"))
    for key in ("model", "coordinates", "bodies", "total_mass", "muscles", "contacts", "motors"):
        check(key in tinamou, "info --json has no key " + key)
    check(len(tinamou["coordinates"]) == 18, "tinamou: %d coordinates" % len(tinamou["coordinates"]))
    check(len(tinamou["muscles"]) == 72, "tinamou: %d muscles" % len(tinamou["muscles"]))
    check(abs(tinamou["total_mass"] - 0.545) < 0.01, "tinamou: %g kg" % tinamou["total_mass"])
    check(tinamou.get("units", {}).get("total_mass") == "kg", "info --json: the unit of total_mass is not kg")
    # --edits: a model variant's edits, applied and listed.
    variant = model(ctx, "coelophysis/variants/cranial_com.json")
    edited = info_json(ctx, model(ctx, "coelophysis/coelophysis.urdf"), "--edits", variant)
    check(edited.get("model_edits"), "info --edits lists no model edits")
    ctx.run("predgait", ["info", ctx.path("no_such_model.urdf")], 1)


@case("predgait_fit_muscles")
def predgait_fit_muscles(ctx):
    # A copy of the planar walker, so the fit runs and caches in this folder.
    urdf = ctx.path("planar_walker.urdf")
    shutil.copy(model(ctx, "planar_walker/planar_walker.urdf"), urdf)
    cache = ctx.path("planar_walker.mtu-polynomials")
    for from_cache in (False, True):
        fit = json.loads(ctx.run("predgait", ["fit-muscles", urdf, "--json"], 0))
        check(fit["from_cache"] is from_cache, "from_cache %r, expected %r" % (fit["from_cache"], from_cache))
        check(os.path.realpath(fit["cache_file"]) == os.path.realpath(cache), "cache file " + fit["cache_file"])
        check(len(fit["muscles"]) == 18 and fit["failed"] == [], "fit: %d muscles, failed %r" % (len(fit["muscles"]), fit["failed"]))
        check(all(m["converged"] and m["rmse_length"] < 1e-3 for m in fit["muscles"]), "a muscle's fit is poor")
        read(cache)
    text = ctx.run("predgait", ["fit-muscles", urdf], 0)
    check("read from " in text, "fit-muscles (text) did not report the cache")


def tiny_problem(ctx, shipped, name, **sets):
    """A copy of a shipped problem file, its paths made absolute, on the tiny mesh."""
    with open(shipped) as f:
        p = json.load(f)
    folder = os.path.dirname(shipped)
    for key in ("model", "initial_guess", "model_variant"):
        if key in p and "${" not in p[key] and os.path.exists(os.path.join(folder, p[key])):
            p[key] = os.path.join(folder, p[key])
    p.setdefault("mesh", {})["intervals"] = INTERVALS
    p.setdefault("ipopt", {})["max_iter"] = ITERATIONS
    p.update(sets)
    path = ctx.path(name)
    with open(path, "w") as f:
        json.dump(p, f, indent=1)
    return path, p


def solve_problem_file(ctx, stem, reference=False, **expected):
    if reference:
        ctx.reference()
    shipped = os.path.join(ctx.source, "examples", "problems", stem + ".json")
    goals = json.loads(ctx.run("predgait", ["solve", shipped, "--print-problem"], 0))
    check(goals.get("objective"), "--print-problem prints no objective")
    problem, p = tiny_problem(ctx, shipped, stem + ".json")
    out = ctx.path("out")
    stdout = ctx.run("predgait", ["solve", problem, "--out", out], 1)
    check("did not converge" in stdout and "results in " + out in stdout, "no 'did not converge ... results in OUT' line")
    # The folder holds the problem it solved, which reads as the same problem.
    solved = read_json(os.path.join(out, "problem.json"))
    check(solved.get("speed") == p["speed"] and solved.get("mesh") == p.get("mesh"), "problem.json: %r" % solved)
    again = json.loads(ctx.run("predgait", ["solve", os.path.join(out, "problem.json"), "--print-problem"], 0))
    check(again == json.loads(ctx.run("predgait", ["solve", problem, "--print-problem"], 0)),
          "problem.json prints another problem than the file solved")
    expected.setdefault("muscle_model", p.get("muscle_model", "hill"))
    if expected["muscle_model"] is None:
        del expected["muscle_model"]
    return results_folder(out, iterations=ITERATIONS, target_speed=p["speed"], mesh_intervals=INTERVALS, **expected)


@case("predgait_solve_biped3d_walk")
def predgait_solve_biped3d_walk(ctx):
    solve_problem_file(ctx, "biped3d_walk")
    ctx.run("predgait", ["solve", ctx.path("biped3d_walk.json")], 2)


@case("predgait_solve_moco_2d_walk")
def predgait_solve_moco_2d_walk(ctx):
    # Its Hill MTUs have rigid tendons; summary.json names the model the
    # problem asked for ("hill"), not whether there are tendon states.
    s = solve_problem_file(ctx, "moco_2d_walk", reference=True)
    check(s["model"] and "muscle_excitation" in json.dumps(s["goals"]), "summary.json goals: %r" % s["goals"])


@case("predgait_solve_predsim_falisse2022_walk")
def predgait_solve_predsim_falisse2022_walk(ctx):
    s = solve_problem_file(ctx, "predsim_falisse2022_walk", reference=True)
    check(len(s.get("model_edits", [])) > 0, "summary.json lists no model edits")


# The smallest problem: the planar walker on 2 intervals.
def planar_problem(ctx, **sets):
    p = {"model": "planar_walker/planar_walker.urdf", "speed": 1.2, "mesh": {"intervals": 2},
         "ipopt": {"max_iter": ITERATIONS}, "threads": 1}
    p.update(sets)
    path = ctx.path("planar_walker.json")
    with open(path, "w") as f:
        json.dump(p, f)
    return path


@case("predgait_check_derivatives")
def predgait_check_derivatives(ctx):
    problem = planar_problem(ctx)
    stdout = ctx.run("predgait", ["check-derivatives", problem, "--hessian"], 0)
    check("PASSED: max relative error" in stdout, "no PASSED line for the Jacobian")
    check("PASSED: hessian max relative error" in stdout, "no PASSED line for the Hessian")
    # An impossible tolerance fails, exit 1.
    stdout = ctx.run("predgait", ["check-derivatives", problem, "--tolerance", "1e-300"], 1)
    check("FAILED" in stdout, "no FAILED line at tolerance 1e-300")


@case("predgait_study")
def predgait_study(ctx):
    # Two runs, the second warm-started from the first, which does not converge.
    study = ctx.path("study.json")
    with open(study, "w") as f:
        json.dump({"problem": {"model": "planar_walker/planar_walker.urdf", "speed": 1.2,
                               "mesh": {"intervals": INTERVALS}, "ipopt": {"max_iter": ITERATIONS}},
                   "runs": [{"name": "slow", "set": {"speed": 1.0}},
                            {"name": "fast", "set": {"speed": 1.4}, "warm_start_from": "slow"}]}, f)
    out = ctx.path("out")
    ctx.run("predgait", ["study", study, "--out", out, "--jobs", 1], 0)
    results = read_json(os.path.join(out, "results.json"))
    check([r["name"] for r in results["runs"]] == ["slow", "fast"], "results.json runs %r" % results["runs"])
    with open(os.path.join(out, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    check([r["name"] for r in rows] == ["slow", "fast"], "results.csv rows %r" % rows)
    summaries = {}
    for r, speed in zip(rows, (1.0, 1.4)):
        check(r["status"] == "not_converged" and r["iterations"] == str(ITERATIONS), "results.csv row %r" % r)
        summaries[r["name"]] = results_folder(os.path.join(out, "runs", r["name"]), iterations=ITERATIONS,
                                              target_speed=speed, mesh_intervals=INTERVALS)
        read(os.path.join(out, "logs", r["name"] + ".log"))
        read(os.path.join(out, "problems", r["name"] + ".json"))
    read(os.path.join(out, "study.json"))
    # Resumed: a finished run is never solved again.
    before = os.path.getmtime(os.path.join(out, "runs", "fast", "summary.json"))
    ctx.run("predgait", ["study", study, "--out", out, "--jobs", 1], 0)
    check(os.path.getmtime(os.path.join(out, "runs", "fast", "summary.json")) == before, "a rerun solved a finished run again")
    status = ctx.run("predgait", ["study", "--status", out], 0)
    check("2 runs finished (0 converged); 2 of 2 chains complete" in status, "--status: " + status)
    os.remove(os.path.join(out, "results.csv"))
    ctx.run("predgait", ["study", "--collect", out], 0)
    read(os.path.join(out, "results.csv"))

    # --slurm --dry-run: the array script, one task per chain, nothing
    # submitted or solved; then task 0's command, run here.
    grid = ctx.path("grid.json")
    with open(grid, "w") as f:
        json.dump({"problem": {"model": "planar_walker/planar_walker.urdf", "mesh": {"intervals": INTERVALS},
                               "ipopt": {"max_iter": ITERATIONS}}, "grid": {"speed": [1.0, 1.4]}}, f)
    slurm = ctx.path("slurm")
    ctx.run("predgait", ["study", grid, "--out", slurm, "--slurm", "--dry-run"], 0)
    contains(os.path.join(slurm, "slurm", "study.sbatch"), "#SBATCH --array=0-1", "study --chain")
    check(not os.path.exists(os.path.join(slurm, "slurm", "job_id")), "--dry-run submitted a job")
    check(os.listdir(os.path.join(slurm, "runs")) == [], "--dry-run solved runs")
    ctx.run("predgait", ["study", "--chain", 0, slurm], 0)
    results_folder(os.path.join(slurm, "runs", "speed_1"), iterations=ITERATIONS, target_speed=1.0)
    status = ctx.run("predgait", ["study", "--status", slurm], 1)
    check("1 of 2 chains complete" in status, "--status: " + status)
    ctx.run("predgait", ["study", "--collect", slurm], 1)


@case("predgait_study_coelophysis_tail_tests")
def predgait_study_coelophysis_tail_tests(ctx):
    # README's study file, every run on the tiny mesh and iteration cap.
    shipped = os.path.join(ctx.source, "examples", "studies", "coelophysis_tail_tests.json")
    with open(shipped) as f:
        study = json.load(f)
    study["problem"] = os.path.normpath(os.path.join(os.path.dirname(shipped), study["problem"]))
    study.setdefault("set", {}).update({"mesh.intervals": INTERVALS, "ipopt.max_iter": ITERATIONS})
    for r in study["runs"]:
        r.get("set", {}).pop("ipopt.max_iter", None)
    path = ctx.path("coelophysis_tail_tests.json")
    with open(path, "w") as f:
        json.dump(study, f, indent=1)
    out = ctx.path("out")
    ctx.run("predgait", ["study", path, "--out", out, "--jobs", 2], 0, timeout=1800)
    results = read_json(os.path.join(out, "results.json"))
    check([r["name"] for r in results["runs"]] == [r["name"] for r in study["runs"]], "results.json runs")
    for r in results["runs"]:
        check(r["status"] == "not_converged", "run %s: %s" % (r["name"], r["status"]))
        results_folder(os.path.join(out, "runs", r["name"]), iterations=ITERATIONS, mesh_intervals=INTERVALS)
    # The comparison report (docs/analysis.md): BASENAME.json, BASENAME.md.
    basename = study["report"]["basename"]
    report = read_json(os.path.join(out, basename + ".json"))
    check(report, basename + ".json is empty")
    contains(os.path.join(out, basename + ".md"), study["report"]["title"])


@case("predgait_convert_osim_to_urdf")
def predgait_convert_osim_to_urdf(ctx):
    osim = os.path.join(ctx.source, "tests", "data", "good_osim", "wrapped_leg.osim")
    urdf = ctx.path("wrapped_leg.urdf")
    stdout = ctx.run("predgait", ["convert", osim, urdf], 0)
    check("wrote " + urdf in stdout, "no 'wrote OUT' line")
    contains(urdf, "<robot")
    a, b = info_json(ctx, osim), info_json(ctx, urdf)
    for key in ("coordinates", "muscles", "contacts"):
        check([c["name"] for c in a[key]] == [c["name"] for c in b[key]], "the .urdf's %s differ from the .osim's" % key)
    check(abs(a["total_mass"] - b["total_mass"]) < 1e-9, "mass %g -> %g" % (a["total_mass"], b["total_mass"]))
    ctx.run("predgait", ["convert", osim, osim], 1)


@case("predgait_convert_urdf_to_osim")
def predgait_convert_urdf_to_osim(ctx):
    urdf = model(ctx, "planar_walker/planar_walker.urdf")
    osim = ctx.path("planar_walker.osim")
    stdout = ctx.run("predgait", ["convert", urdf, osim], 0)
    check("wrote " + osim in stdout, "no 'wrote OUT' line")
    contains(osim, "<OpenSimDocument", "</OpenSimDocument>")
    a, b = info_json(ctx, urdf), info_json(ctx, osim)
    for key in ("coordinates", "muscles", "contacts"):
        check([c["name"] for c in a[key]] == [c["name"] for c in b[key]], "the .osim's %s differ from the .urdf's" % key)
    check(abs(a["total_mass"] - b["total_mass"]) < 1e-6, "mass %g -> %g" % (a["total_mass"], b["total_mass"]))


@case("predgait_view")
def predgait_view(ctx):
    out = ctx.path("out")
    ctx.run("predgait", ["solve", planar_problem(ctx), "--out", out], 1)
    os.remove(os.path.join(out, "view.html"))
    stdout = ctx.run("predgait", ["view", out], 0)
    check("wrote " + out + "/view.html" in stdout, "no 'wrote OUT/view.html' line")
    page = ctx.path("page.html")
    ctx.run("predgait", ["view", out, "--html", page], 0)
    for html in (os.path.join(out, "view.html"), page):
        text = contains(html, "<html", "</html>", "planar_walker")
        check(len(text) > 100000, "%s: %d bytes, too small to hold three.js" % (html, len(text)))
    ctx.run("predgait", ["view", ctx.path("no_such_folder")], 1)


@case("predgait_sensitivity")
def predgait_sensitivity(ctx):
    # A converged solve (the planar walker on 4 intervals, solved tightly).
    out = ctx.path("out")
    ctx.run("predgait", ["solve", planar_problem(ctx, mesh={"intervals": 4}, ipopt={"tol": 1e-8}), "--out", out], 0)
    params = ctx.path("params.json")
    with open(params, "w") as f:
        json.dump({"parameters": ["link.pelvis.mass", "problem.speed"],
                   "groups": [{"name": "legs", "parameters": ["link.femur_*.mass", "link.tibia_*.mass"]}],
                   "metrics": ["stride_length", "peak_vertical_grf_bw"]}, f)
    stdout = ctx.run("predgait", ["sensitivity", out, "--parameters", params, "--validate", "1", "--out", ctx.path("s")], 0)
    check("3 parameters" in stdout and "wrote " + ctx.path("s") + "/sensitivity.json" in stdout, stdout)
    check("validation: " in stdout, "no validation line: " + stdout)
    s = read_json(ctx.path("s", "sensitivity.json"))
    check([p["name"] for p in s["parameters"]].count("legs") == 1, "no group 'legs'")
    check(s["kkt"]["inertia_as_expected"], "KKT inertia %r" % s["kkt"]["inertia"])
    check(set(s["metrics"]) == {"stride_length", "peak_vertical_grf_bw"}, "metrics %r" % list(s["metrics"]))
    check(len(s["validation"]) == 1, "validation runs: %d" % len(s["validation"]))
    contains(ctx.path("s", "sensitivity.md"), "| rank | parameter |", "legs")
    contains(ctx.path("s", "sensitivity.svg"), "<svg")
    listed = ctx.run("predgait", ["sensitivity", out, "--list-parameters"], 0)
    check("link.femur_r.mass" in listed and "(and link.femur_l.mass)" in listed, "--list-parameters: " + listed[:300])
    # The default folder is inside the results folder; a non-converged one is refused.
    ctx.run("predgait", ["sensitivity", out, "--parameters", params], 0)
    read_json(os.path.join(out, "sensitivity", "sensitivity.json"))
    loose = ctx.path("loose")
    ctx.run("predgait", ["solve", planar_problem(ctx), "--out", loose], 1)
    ctx.run("predgait", ["sensitivity", loose], 1)
    # Never replaces a folder that is not an earlier analysis (here: the results folder itself).
    err = ctx.run("predgait", ["sensitivity", out, "--parameters", params, "--out", out], 1)
    read_json(os.path.join(out, "summary.json"))
    ctx.run("predgait", ["sensitivity"], 2)


@case("predgait_compare")
def predgait_compare(ctx):
    out = ctx.path("out")
    ctx.run("predgait", ["solve", planar_problem(ctx), "--out", out], 1)
    # A gait against its own coordinates: nothing to tell apart.
    stdout = ctx.run("predgait", ["compare", out, os.path.join(out, "coordinates.mot"), "--out", ctx.path("self")], 0)
    check("wrote " + ctx.path("self") + "/compare.json" in stdout, "no 'wrote DIR/compare.json' line")
    c = read_json(ctx.path("self", "compare.json"))
    check(c["reference_cycles"] == 1 and c["mean_rotational_rms_deg"] < 1e-6 and c["phase_shift_percent"] == 0,
          "self-comparison: %r" % {k: c[k] for k in ("reference_cycles", "mean_rotational_rms_deg", "phase_shift_percent")})
    names = [s["name"] for s in c["coordinates"]]
    check("knee_angle_r" in names and "pelvis_tx" not in names, "compared coordinates: %r" % names)
    for name in names:
        contains(ctx.path("self", "compare_" + name + ".svg"), "<svg", "predgait", "reference")
    contains(ctx.path("self", "compare.md"), "Mean RMS", "stride length")
    # The default output folder is inside the results folder.
    ctx.run("predgait", ["compare", out, os.path.join(out, "coordinates.mot")], 0)
    read_json(os.path.join(out, "compare_coordinates", "compare.json"))
    ctx.run("predgait", ["compare", ctx.path("no_such_folder"), os.path.join(out, "coordinates.mot")], 1)
    ctx.run("predgait", ["compare", out], 2)


# ------------------------------------------------------------ README's option lists
OPTION = re.compile(r"(?<![\w-])(--[a-z][a-z0-9-]*)")


def options_in(text):
    """The --options a text names, --help (every program's) left out."""
    return set(OPTION.findall(text)) - {"--help"}


def help_options(text):
    """The options a --help text lists: after its "options:" line where it has one."""
    return options_in(text.split("\noptions:\n", 1)[1] if "\noptions:\n" in text else text)


def readme_section(readme, title):
    m = re.search(r"^## %s\n(.*?)(?=^## |\Z)" % re.escape(title), readme, re.S | re.M)
    check(m, "README.md has no section '## %s'" % title)
    return m.group(1)


def readme_example_options(readme):
    """{program: options} from the bullets of README's "Predicting a gait":
    '* ... `prog`, `prog2`: `--a X`, `--b`; `prog2` also `--c`.'"""
    section = readme_section(readme, "Predicting a gait")
    bullets = re.findall(r"^\* (.*?)(?=^\* |^\s*$)", section, re.S | re.M)
    programs = {}
    for bullet in bullets:
        head, _, body = bullet.partition(": ")
        parts = body.split(";")
        common = options_in(parts[0])
        for name in re.findall(r"`([a-z0-9_]+)`", head):
            programs[name] = set(common)
        for part in parts[1:]:
            also = re.match(r"\s*(.*?) also (.*)", part, re.S)
            if also:
                for name in re.findall(r"`([a-z0-9_]+)`", also.group(1)):
                    check(name in programs, "README.md: %s takes extra options but is not in its bullet" % name)
                    programs[name] |= options_in(also.group(2))
    return programs


def readme_command_options(readme):
    """{verb: options} from README's "Command line" lines (code and comment)."""
    verbs = {}
    for verb, rest in re.findall(r"^\s+predgait ([a-z][a-z-]*)(.*)$", readme_section(readme, "Command line"), re.M):
        verbs.setdefault(verb, set()).update(options_in(rest))
    return verbs


@case("readme_lists_every_option")
def readme_lists_every_option(ctx):
    # README.md names exactly the options each program's --help lists: each
    # example program (every one examples/ builds) and each predgait command.
    with open(os.path.join(ctx.source, "README.md")) as f:
        readme = f.read()
    problems = []
    examples = readme_example_options(readme)
    built = {os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(ctx.source, "examples", "*.cpp"))}
    for name in sorted(built - set(examples)):
        problems.append("README.md lists no options of example program %s" % name)
    for name in sorted(set(examples) - built):
        problems.append("README.md lists options of %s, which examples/ does not build" % name)
    for name in sorted(set(examples) & built):
        if name == "opensim_2d_walk":
            try:
                ctx.reference()  # it reads its model before anything else
            except Skipped as e:
                print("not checked: %s (%s)" % (name, e))
                continue
        listed = help_options(ctx.run(name, ["--help"], 0))
        if listed != examples[name]:
            problems.append("%s: README.md lists %s; --help lists %s" % (name, sorted(examples[name]), sorted(listed)))
    verbs = readme_command_options(readme)
    usage = ctx.run("predgait", ["--help"], 0)
    for verb in re.findall(r"^  ([a-z][a-z-]*) ", usage, re.M):
        if verb not in verbs:
            problems.append("README.md's Command line shows no `predgait %s`" % verb)
            continue
        listed = help_options(ctx.run("predgait", [verb, "--help"], 0))
        if listed != verbs[verb]:
            problems.append("predgait %s: README.md lists %s; --help lists %s" % (verb, sorted(verbs[verb]), sorted(listed)))
    for p in problems:
        print("MISMATCH: " + p)
    check(not problems, "%d program(s) whose README options differ from their --help" % len(problems))


# ------------------------------------------------------------ licence and citation
@case("citation_matches_version")
def citation_matches_version(ctx):
    # CITATION.cff names the version of the top-level CMakeLists.txt's
    # project() (so the two cannot drift), and the licence the root's LICENSE
    # holds; README.md points to both files.
    with open(os.path.join(ctx.source, "CMakeLists.txt")) as f:
        project = re.search(r"^project\(predgait\s+VERSION\s+([0-9][0-9.]*)", f.read(), re.M)
    check(project, "CMakeLists.txt has no 'project(predgait VERSION X.Y.Z'")
    citation = read(os.path.join(ctx.source, "CITATION.cff"))
    fields = dict(re.findall(r"^([a-z-]+):[ \t]*\"?([^\"\n]*?)\"?[ \t]*$", citation, re.M))
    check(fields.get("cff-version") == "1.2.0", "CITATION.cff: cff-version %r, expected 1.2.0" % fields.get("cff-version"))
    check(fields.get("version") == project.group(1),
          "CITATION.cff: version %r, CMakeLists.txt's project version %s" % (fields.get("version"), project.group(1)))
    check(fields.get("license") == "Apache-2.0", "CITATION.cff: license %r, expected Apache-2.0" % fields.get("license"))
    contains(os.path.join(ctx.source, "LICENSE"), "Apache License", "Version 2.0, January 2004")
    contains(os.path.join(ctx.source, "NOTICE"), "Copyright 2026 the predgait authors")
    with open(os.path.join(ctx.source, "README.md")) as f:
        section = readme_section(f.read(), "Licence and citation")
    for name in ("LICENSE", "NOTICE", "CITATION.cff"):
        check(name in section, "README.md's Licence and citation section does not name " + name)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case", nargs="?")
    parser.add_argument("--list", action="store_true", help="print the cases")
    parser.add_argument("--build")
    parser.add_argument("--source")
    parser.add_argument("--reference")
    args = parser.parse_args()
    if args.list:
        print("\n".join(sorted(CASES)))
        return 0
    if args.case not in CASES:
        print("smoke.py: no case %r (cases: %s)" % (args.case, ", ".join(sorted(CASES))))
        return 1
    ctx = Context(args, args.case)
    try:
        CASES[args.case](ctx)
    except Skipped as e:
        print("SKIP: " + str(e))
        return SKIP
    except Failed as e:
        print("FAILED: %s\n(the programs' files are in %s)" % (e, ctx.work))
        return 1
    shutil.rmtree(ctx.work, ignore_errors=True)
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
