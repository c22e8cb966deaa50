#!/usr/bin/python3
"""readme_figures: regenerate every figure README.md reports from a command and compare.

Each entry of FIGURES names a README anchor (a template that must match the whitespace-
normalised README exactly once, so that a reworded README fails loudly instead of being
skipped), the run that regenerates the figure (a hominglab-cli command or a test program
with --gtest_filter whose "[ measured ]" line prints it), how the value is read from that run
(its stdout, or a CSV or JSON file it wrote) and the tolerance with its reason.

Anchor templates: literal text, with
  {}   a number that is compared (thousands separators allowed: 1,492),
  {t}  a number that is not compared here (a timing, or a cell another figure checks).
Tolerances: README rounding is always allowed: half a unit of the README's last printed digit,
plus half a unit of the regenerated value's last printed digit when the two are printed to
different precision (equal precision means the same rounding of the same number: equal).
A figure may add a margin (stated with its reason) or replace the rule by an absolute
tolerance. Most results are deterministic (fixed seeds, any thread count), so the margin is 0.

Run from CMake (tests/readme/CMakeLists.txt: ctest -L readme) or by hand:
  readme_figures.py --cli build/app/cli/hominglab-cli --source . --build build [--tier fast|slow|all]
                    [--only ID,...] [--list] [--threads N] [--keep DIR [--reuse]]
Exit 0 when every selected figure matches, 1 when one does not or an anchor is missing or
ambiguous, 2 on bad arguments, 77 when figures were skipped and none failed. Python 3
standard library only.
"""

import argparse
import csv
import glob
import io
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

# ----------------------------------------------------------------------------------------------
# Numbers and templates

NUMBER = r"[-+]?(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?(?:[eE][-+]?\d+)?"


def normalise(text):
    return re.sub(r"\s+", " ", text).strip()


def to_float(text):
    if isinstance(text, (int, float)):
        return float(text)
    return float(text.replace(",", ""))


def ulp(value):
    """The unit of the last printed digit of a number's text; None for a full-precision float."""
    if not isinstance(value, str):
        return None
    m = re.fullmatch(r"[-+]?[\d,]*(?:\.(\d+))?(?:[eE]([-+]?\d+))?", value.strip())
    if not m:
        raise ValueError("not a number: %r" % value)
    decimals = len(m.group(1) or "")
    exponent = int(m.group(2) or 0)
    return 10.0 ** (exponent - decimals)


def rounding_tolerance(readme, now):
    a, b = ulp(readme), ulp(now)
    if b is None:
        return 0.5 * a
    if math.isclose(a, b):
        return 0.0
    return 0.5 * a + 0.5 * b


def compile_template(template):
    """Regex of a template; groups: one per {} (compared) and {t} (ignored); kinds lists which."""
    parts = re.split(r"(\{\}|\{t\})", normalise(template))
    out, kinds = [], []
    for p in parts:
        if p == "{}":
            out.append("(" + NUMBER + ")")
            kinds.append("value")
        elif p == "{t}":
            out.append("(" + NUMBER + ")")
            kinds.append("ignored")
        else:
            out.append(re.escape(p))
    rx = "".join(out)
    first, last = parts[0] if parts[0] else parts[1], parts[-1] if parts[-1] else parts[-2]
    if first in ("{}", "{t}") or re.match(r"\w", first):
        rx = r"(?<![\w.-])" + rx
    if last in ("{}", "{t}"):
        rx += r"(?![\d])"
    elif re.search(r"\w$", last):
        rx += r"(?!\w)"
    return re.compile(rx), kinds


def template_values(template, text, where):
    """The compared numbers of `template` in normalised `text`; it must match exactly once."""
    rx, kinds = compile_template(template)
    found = list(rx.finditer(normalise(text)))
    if len(found) != 1:
        raise Missing("%s: the anchor matches %d times (must be once): %s" % (where, len(found), template))
    return [g for g, k in zip(found[0].groups(), kinds) if k == "value"]


class Missing(Exception):
    """An anchor, a line or a file that should be there and is not."""


class Skipped(Exception):
    """A figure whose input is absent (the shared recordings) and not required."""


# ----------------------------------------------------------------------------------------------
# Runs: one command each, run once, shared by every figure that reads it


class Env:
    def __init__(self, args, tmp):
        self.cli = os.path.abspath(args.cli)
        self.source = os.path.abspath(args.source)
        self.build = os.path.abspath(args.build) if args.build else None
        self.data = os.path.normpath(os.path.join(self.source, "..", "shared", "datasets"))
        self.threads = str(args.threads)
        self.tmp = tmp
        self.bins = dict(b.split("=", 1) for b in args.bin)
        self.require_shared = os.environ.get("HOMINGLAB_REQUIRE_SHARED_DATA") == "1"
        self.reuse = args.reuse

    def binary(self, name):
        if name in self.bins:
            return self.bins[name]
        if self.build:
            found = glob.glob(os.path.join(self.build, "tests", "*", name))
            if found:
                return found[0]
        raise Missing("test program %s not found (give --bin %s=PATH or --build)" % (name, name))

    def expand(self, arg):
        return arg.format(src=self.source, data=self.data, threads=self.threads)


class Run:
    """A command: `hominglab-cli ARGS...` (cli) or a test program with a filter (gtest)."""

    def __init__(self, tier, kind, args, shared=False):
        self.tier, self.kind, self.args, self.shared = tier, kind, args, shared
        self.result = None

    def argv(self, env):
        if self.kind == "cli":
            return [env.cli] + [env.expand(a) for a in self.args]
        if self.kind == "gtest":
            return [env.binary(self.args[0]), "--gtest_filter=" + self.args[1]]
        raise ValueError(self.kind)

    def describe(self):
        if self.kind == "cli":
            return "hominglab-cli " + " ".join(self.args)
        return "%s --gtest_filter=%s" % tuple(self.args)


class Result:
    def __init__(self, folder, stdout, rc, seconds):
        self.folder, self.stdout, self.rc, self.seconds = folder, stdout, rc, seconds

    def path(self, name):
        p = os.path.join(self.folder, name)
        if not os.path.exists(p):
            raise Missing("the run wrote no %s" % name)
        return p

    def json(self, name):
        with open(self.path(name)) as f:
            return json.load(f)

    def csv(self, name):
        with open(self.path(name), newline="") as f:
            return list(csv.DictReader(f))


def execute(key, run, env):
    if run.result is not None:
        return run.result
    if run.shared and not os.path.isdir(os.path.join(env.data, "rgbd-office-5")):
        message = "%s absent" % os.path.join(env.data, "rgbd-office-5")
        run.result = Skipped(message) if not env.require_shared else Missing(message + " (required)")
        return run.result
    folder = os.path.join(env.tmp, re.sub(r"[^\w.-]", "_", key))
    os.makedirs(folder, exist_ok=True)
    environ = dict(os.environ, HOMINGLAB_SOURCE_ROOT=env.source,
                   HOMINGLAB_CACHE=os.path.join(env.tmp, "features.sqlite"))
    try:
        argv = run.argv(env)
    except Missing as e:
        run.result = e
        return run.result
    saved = os.path.join(folder, ".readme_figures_run.json")
    if env.reuse and os.path.exists(saved):
        with open(saved) as f:
            s = json.load(f)
        if s["argv"] == argv:
            run.result = Result(folder, s["stdout"], s["rc"], s["seconds"])
            sys.stdout.write("  reused %-31s %7.1f s  %s\n" % (key, s["seconds"], run.describe()))
            return run.result
    start = time.monotonic()
    p = subprocess.run(argv, cwd=folder, env=environ, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    seconds = time.monotonic() - start
    run.result = Result(folder, p.stdout, p.returncode, seconds)
    with open(saved, "w") as f:
        json.dump({"argv": argv, "stdout": p.stdout, "rc": p.returncode, "seconds": seconds}, f)
    if p.returncode != 0:
        tail = (p.stderr.strip().splitlines() or [""])[-1]
        sys.stdout.write("  note: %s exited %d (%s)\n" % (run.describe(), p.returncode, tail[:200]))
    sys.stdout.write("  ran %-34s %7.1f s  %s\n" % (key, seconds, run.describe()))
    sys.stdout.flush()
    return run.result


# ----------------------------------------------------------------------------------------------
# Reading values from a run


def same(template=None):
    """The README template itself (or `template`) on the run's stdout: for printed transcripts."""
    def get(r, fig):
        return template_values(template or fig.readme, r.stdout, "the output")
    return get


def from_result(fn):
    """fn(result) -> values; with several runs, fn(list of results)."""
    return lambda r, fig: fn(r)


def integer(v):
    return str(int(v))


# ----------------------------------------------------------------------------------------------
# Figures


class Fig:
    def __init__(self, id, readme, run, get, labels=None, margin=0.0, abs_tol=None, relation="approx",
                 why="README rounding; deterministic (fixed seeds, any thread count)"):
        self.id, self.readme, self.run, self.get = id, readme, run, get
        self.labels, self.margin, self.abs_tol, self.relation, self.why = labels, margin, abs_tol, relation, why


def compare(fig, readme, now):
    """(ok, tolerance) of one value."""
    r, n = to_float(readme), to_float(now)
    if fig.relation == "lt":  # the README says "< r"
        return n < r, None
    if fig.relation == "le":
        return n <= r + rounding_tolerance(readme, now), None
    tol = fig.abs_tol if fig.abs_tol is not None else rounding_tolerance(readme, now) + fig.margin
    return abs(r - n) <= tol * (1 + 1e-9) + 1e-12, tol


RUNS = {}
FIGURES = []


def run(key, tier, *args, kind="cli", shared=False):
    RUNS[key] = Run(tier, kind, list(args), shared)
    return key


def gtest(key, tier, binary, filt):
    return run(key, tier, binary, filt, kind="gtest")


def fig(*a, **k):
    FIGURES.append(Fig(*a, **k))


# ==============================================================================================
# The table. Ids: README section, then the figure. Runs are shared: each command runs once.
#
# Number patterns for the test programs' "[ measured ]" lines.
N = r"([-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?)"

# -- The two commands: `hominglab-cli info datasets/lab-stereo` ------------------------------
run("info", "fast", "info", "{src}/datasets/lab-stereo")
fig("cli.info.lab-stereo",
    "views {} strip stereo-strip {} x {}, depth16 ({} m/unit), {} sub-images grid {} x {} cells, spacing {} x {} m, "
    "origin ({}, {}) m snapshots {} set home {} set current {} sensors ground truth {}/{}, IMU {}/{}, "
    "compass {}/{}, sonar {}/{} valid {} images decoded",
    "info", same(),
    labels=["views", "width", "height", "depth_unit", "sub_images", "nx", "ny", "dx", "dy", "x0", "y0",
            "snapshots", "home", "current", "truth", "truth_of", "imu", "imu_of", "compass", "compass_of", "sonar",
            "sonar_of", "images"])

# -- hominglab-cli: exit codes (0 above; 2 for a usage error) -----------------------------------
run("usage-error", "fast", "info", "{src}/datasets/lab-stereo", "--no-such-option")
fig("cli.exit-codes", "Exit codes: {} ok, {t} runtime error, {} usage or bad input", ("info", "usage-error"),
    from_result(lambda rs: [integer(rs[0].rc), integer(rs[1].rc)]), labels=["ok", "usage"],
    why="exit codes of `info` on the sample and with an unknown option (130: cli_interrupt_leaves_nothing)")

# -- hominglab-cli: `home` on lab-stereo, home -> g_0_2 (the printed transcript; times aside) --
run("home.g_0_2", "fast", "home", "{src}/datasets/lab-stereo", "--home", "home", "--current", "g_0_2",
    "--method", "all", "--preset", "table-4.1")
fig("cli.home.g_0_2.matches",
    "home home -> current g_0_2: {} / {} features, {} matches kept ({} with depth in both views) "
    "truth: direction {} deg, distance {} m, heading change {} deg",
    "home.g_0_2", same(),
    labels=["home_features", "current_features", "kept", "with_depth", "true_dir", "true_dist", "true_head"])
ROW_ALL = ["used", "dir", "dist", "head", "time", "err_dir", "err_head", "err_dist"]
for method, cells in [("hsv", "{} {} {} {} {t} {} {} {}"), ("rhsv", "{} {} {} {} {t} {} {} {}"),
                      ("argyros", "{} {} - - {t} {} - -"), ("goedeme-ransac", "{} {} - {} {t} {} {} -"),
                      ("goedeme-ekf", "{} {} - {} {t} {} {} -"), ("alv", "{} {} - {} {t} {} {} -"),
                      ("predsearch", "{} {} - {} {t} {} {} -"), ("grad-aw", "{} {} - {} {t} {} {} -"),
                      ("grad-nw", "{} {} - {} {t} {} {} -"), ("grad-kw", "{} {} - {} {t} {} {} -"),
                      ("rigid", "{} {} {} {} {t} {} {} {}")]:
    labels = [c for tok, c in zip(cells.split(), ROW_ALL) if tok == "{}"]
    fig("cli.home.g_0_2." + method, "%s ok %s" % (method, cells), "home.g_0_2", same(), labels=labels)


def rx_values(text, pattern):
    m = re.findall(pattern, text)
    if len(m) != 1:
        raise Missing("%d lines match %r (must be one)" % (len(m), pattern))
    return list(m[0]) if isinstance(m[0], tuple) else [m[0]]


def worst(r, method):
    """A method's largest "worst" direction error over the [ measured ] lines of the run."""
    found = re.findall(r"\[ measured \] %s\s+worst\s+%s deg" % (re.escape(method), N), r.stdout)
    if not found:
        raise Missing("no measured line for %s" % method)
    return max(found, key=to_float)


# -- Correspondences: KLT on a rendered route (features_klt_test) --------------------------------
gtest("klt.route", "fast", "features_klt_test", "KltTracker.TracksPinholeRouteWithinOnePixel")
fig("features.klt.median",
    "median error {} px against ground truth on a rendered {}-frame route (`features_klt_test`)",
    "klt.route", from_result(lambda r: rx_values(r.stdout, r"pinhole \d+x\d+, (\d+) frames: \d+ errors, median " + N +
                                                  " px")[::-1]),
    labels=["median_px", "frames"])

# -- Correspondences: upright SIFT on the rolled home of lab-stereo (`home`, --json) -------------
run("home.g_0_1", "fast", "home", "{src}/datasets/lab-stereo", "--home", "home", "--current", "g_0_1",
    "--method", "hsv,rhsv", "--json")
run("home.rolled.g_0_1", "fast", "home", "{src}/datasets/lab-stereo", "--home", "home-rolled", "--current", "g_0_1",
    "--method", "hsv,rhsv", "--json")


def home_json(r):
    return json.loads(r.stdout)


def head_err(r, method):
    return next(m for m in home_json(r)["methods"] if m["method"] == method)["error"]["heading_change_deg"]


fig("features.rolled-home.g_0_1",
    "from g_0_1 the rolled home keeps {} matches instead of {} and HSV's heading error grows from {} to {} degrees; "
    "RHSV's levelling cannot bring the lost matches back ({})",
    ("home.rolled.g_0_1", "home.g_0_1"),
    from_result(lambda rs: [integer(home_json(rs[0])["matches"]["kept"]), integer(home_json(rs[1])["matches"]["kept"]),
                            head_err(rs[1], "hsv"), head_err(rs[0], "hsv"), head_err(rs[0], "rhsv")]),
    labels=["rolled_kept", "level_kept", "hsv_level", "hsv_rolled", "rhsv_rolled"])

# -- Homing methods: build/tests/homing/homing_test | grep measured -----------------------------
gtest("perfect.structure", "fast", "homing_test", "PerfectData.StructureMethodsAreExactOnAnyLayout")
fig("homing.perfect.structure",
    "with perfect data `rigid`, `goedeme-ransac`, `goedeme-ekf` have {} degree direction error",
    "perfect.structure", from_result(lambda r: [max((worst(r, m) for m in ("rigid", "goedeme-ransac", "goedeme-ekf")),
                                                    key=to_float)]),
    why="README rounding (the worst of the three methods); deterministic")
gtest("perfect.isotropic", "fast", "homing_test",
      "PerfectData.BearingOnlyMethodsAreExactWithinTheirBiasOnIsotropicLandmarks")
fig("homing.perfect.isotropic",
    "on isotropic landmarks `alv`, `grad-aw` {}, `grad-kw` {}, `argyros` {}, `predsearch` {} (its 1 degree grid) "
    "and `grad-nw` {} degrees worst",
    "perfect.isotropic",
    from_result(lambda r: [max(worst(r, "alv"), worst(r, "grad-aw"), key=to_float)] +
                [worst(r, m) for m in ("grad-kw", "argyros", "predsearch", "grad-nw")]),
    labels=["alv,grad-aw", "grad-kw", "argyros", "predsearch", "grad-nw"])
gtest("rhsv.tilt", "fast", "homing_test", "Rhsv.LevelTiltModelRecoversA20DegreeRolledHomeWhereHsvDoesNot")
TILT = r"\[ measured \] " + N + r" deg rolled home, heading-change bias vs level home: HSV " + N + r" deg, RHSV " + N
fig("homing.rhsv.tilt-bias-hsv", "A {} degree rolled home biases HSV's heading change by {} degrees",
    "rhsv.tilt", from_result(lambda r: rx_values(r.stdout, TILT)[:2]), labels=["roll_deg", "hsv_bias_deg"])
fig("homing.rhsv.tilt-bias-rhsv", "and RHSV's by {}; in closed loop", "rhsv.tilt",
    from_result(lambda r: [to_float(rx_values(r.stdout, TILT)[2])]), abs_tol=1e-12,
    why="zero to double precision: the README's 1e-15 and the test's print are rounding noise")
fig("homing.rhsv.tilt-loop",
    "in closed loop HSV ends {} m from home on level ground, {} m with the rolled home, RHSV {} m",
    "rhsv.tilt", from_result(lambda r: rx_values(
        r.stdout, r"mean final error: HSV level " + N + r" m [\d.]+ deg, HSV rolled " + N + r" m [\d.]+ deg, RHSV rolled "
        + N + " m")), labels=["hsv_level", "hsv_rolled", "rhsv_rolled"])
gtest("rhsv.near", "fast", "homing_test", "Rhsv.NearFeatureFilterRemovesMatchesOnANearObstacle")
fig("homing.rhsv.near-filter",
    "(HSV's heading change off by {} degrees and its distance by {} m, RHSV unchanged)", "rhsv.near",
    from_result(lambda r: rx_values(r.stdout, r"near obstacle, error vs clean: HSV " + N + " deg " + N + " m")),
    labels=["heading_deg", "distance_m"])
gtest("hsv.sign", "fast", "homing_test", "Hsv.SignTestAppliedMotionReducesHeadingAndPositionError")
fig("homing.hsv.printed-sign", "test: {}/{} one-step headings get worse with the printed sign", "hsv.sign",
    from_result(lambda r: rx_values(r.stdout, r"one HSV step over (\d+) starts: .*printed sign: heading worse (\d+)")[::-1]),
    labels=["worse", "starts"])

BON_ORDER = ["alv", "grad-aw", "grad-nw", "grad-kw", "predsearch", "predsearch-abs"]


def bearing_row(r, sigma, wrong):
    line = rx_values(r.stdout, r"\[ measured \] compass sigma\s+%s deg, wrong\s+%s%%:([^\n]*)" % (sigma, wrong))[0]
    values = dict(re.findall(r"(\S+) " + N, line))
    return [values[m] for m in BON_ORDER]


for key, filt, title, sigma, wrong in [
        ("no-errors", "WithoutErrorsAllMethodsAreAlike", "| no errors |", "0.0", "0"),
        ("compass10", "WithCompassNoiseOnlineAlvIsBestAndGradientAwClose", "| compass sigma 10 degrees |", "10.0", "0"),
        ("wrong30", "WithWrongMatchesGradientNwAndPredSearchDegradeLeast", "| 30 % wrong correspondences |", "0.0", "30")]:
    gtest("bearing." + key, "fast", "homing_test", "BearingOnlyPaper." + filt)
    fig("homing.bearing-only-300." + key, title + " {} | {} | {} | {} | {} | {} |", "bearing." + key,
        from_result(lambda r, s=sigma, w=wrong: bearing_row(r, s, w)), labels=BON_ORDER)

gtest("ekf.converge", "fast", "homing_test", "LocalMapEkf.ConvergesToTheTruthAndItsCovarianceShrinks")
fig("homing.ekf.converges", "The EKF converges (feature distance error {} % to {} % over {} steps)", "ekf.converge",
    from_result(lambda r: (lambda v: [v[1], v[2], v[0]])(rx_values(
        r.stdout, r"local map EKF, (\d+) steps: feature distance error " + N + "% -> " + N + "%"))),
    labels=["before_%", "after_%", "steps"])
NEES = (r"\[ measured \] PRIOR% prior distance error: mean NEES over (\d+) runs " + N + r" \(dof (\d+), 95% band " + N +
        r"\.\." + N + r"\); after dropping (\d+) features " + N + r" \(dof (\d+), band " + N + r"\.\." + N + r"\)")
gtest("ekf.nees", "fast", "homing_test", "LocalMapEkf.IsConsistentByNeesAndStaysSoAfterDroppingFeatures")
fig("homing.ekf.nees",
    "with {} % prior distance errors the mean NEES over {} runs is {} for {} degrees of freedom and {} for {} after "
    "dropping {} features, inside the 95 % bands of a consistent filter ({} to {}, {} to {})", "ekf.nees",
    from_result(lambda r: (lambda prior, v: [prior, v[0], v[1], v[2], v[6], v[7], v[5], v[3], v[4], v[8], v[9]])(
        *next((p, rx_values(r.stdout, NEES.replace("PRIOR", p))) for p in re.findall(r"\[ measured \] (\d+)% prior distance", r.stdout)))),
    labels=["prior_%", "runs", "nees", "dof", "nees_dropped", "dof_dropped", "dropped", "band_lo", "band_hi",
            "band_dropped_lo", "band_dropped_hi"])
gtest("ekf.nees10", "fast", "homing_test", "LocalMapEkf.TenPercentPriorDistanceErrorsMakeItSlightlyOverconfident")
fig("homing.ekf.nees-10",
    "with {} % prior distance errors it is slightly overconfident ({} and {}, {} % and {} % above)", "ekf.nees10",
    from_result(lambda r: (lambda prior, v: [prior, v[1], v[6], 100 * (to_float(v[1]) / to_float(v[2]) - 1),
                                             100 * (to_float(v[6]) / to_float(v[7]) - 1)])(
        *next((p, rx_values(r.stdout, NEES.replace("PRIOR", p))) for p in re.findall(r"\[ measured \] (\d+)% prior distance", r.stdout)))),
    labels=["prior_%", "nees", "nees_dropped", "above_dof_%", "above_dof_dropped_%"],
    why="README rounding; 'above' is above the degrees of freedom")
gtest("ekf.nees20", "fast", "homing_test", "LocalMapEkf.LargePriorDistanceErrorsMakeThePlainEkfOverconfident")
fig("homing.ekf.nees-20",
    "and with {} % the plain EKF's mean NEES is {} times its degrees of freedom (the iterated update: {} times)",
    "ekf.nees20",
    from_result(lambda r: (lambda v: [v[0], to_float(v[1]) / to_float(v[3]), to_float(v[2]) / to_float(v[3])])(
        rx_values(r.stdout, r"\[ measured \] (\d+)% prior distance error: mean NEES plain EKF " + N + ", iterated EKF " + N +
                  r" \(dof (\d+)\)"))),
    labels=["prior_%", "plain_x_dof", "iterated_x_dof"],
    why="README rounding of the printed NEES (whole numbers) over the degrees of freedom")

# -- Homing methods: rgbd-office-5, every ordered pair (../shared/datasets) --------------------
run("home.rgbd", "fast", "home", "{data}/rgbd-office-5", "--all-pairs", "--method", "rigid,hsv,rhsv", shared=True)
run("home.rgbd.imu", "fast", "home", "{data}/rgbd-office-5", "--all-pairs", "--method", "rigid,hsv,rhsv",
    "--imu-from-truth", shared=True)
run("home.rgbd.json", "fast", "home", "{data}/rgbd-office-5", "--all-pairs", "--method", "rigid", "--json",
    shared=True)
M3 = N + " / " + N + " / " + N


def all_pairs_summary(r, method):
    return rx_values(r.stdout, r"(?m)^%s\s+%s\s+%s\s+\d+\s*$" % (re.escape(method), M3, M3))


fig("homing.rgbd.pairs", "all {} ordered pairs of the five hand-held RGB-D frames", "home.rgbd",
    from_result(lambda r: rx_values(r.stdout, r"(\d+) ordered pairs; errors in degrees as median / mean / max")))
for method in ("rigid", "hsv", "rhsv"):
    fig("homing.rgbd." + method, "| `%s` | {} / {} / {} | {} / {} / {} | {} / {} / {} | {} / {} / {} |" % method,
        ("home.rgbd", "home.rgbd.imu"),
        from_result(lambda rs, m=method: all_pairs_summary(rs[0], m) + all_pairs_summary(rs[1], m)),
        labels=["dir_med", "dir_mean", "dir_max", "head_med", "head_mean", "head_max",
                "imu_dir_med", "imu_dir_mean", "imu_dir_max", "imu_head_med", "imu_head_mean", "imu_head_max"])
fig("homing.rgbd.distances-and-matches", "The pairs are {} to {} m apart, with {} to {} kept matches",
    "home.rgbd.json",
    from_result(lambda r: (lambda rows: [min(x["truth"]["distance_m"] for x in rows),
                                         max(x["truth"]["distance_m"] for x in rows),
                                         integer(min(x["kept"] for x in rows)), integer(max(x["kept"] for x in rows))])(
        home_json(r)["rows"])),
    labels=["min_m", "max_m", "min_kept", "max_kept"])

# -- Vector fields: `field` on datasets/room-panorama -------------------------------------------
run("field.g_4_8", "fast", "field", "{src}/datasets/room-panorama", "--home", "g_4_8", "--method", "all",
    "--out", "field.csv", "--plot", "field.svg", "--threads", "{threads}")
for method, cells in [("hsv", "{} {} - - - {} {t}"), ("rhsv", "{} {} - - - {} {t}"), ("argyros", "{} {} {} {} {} {} {t}"),
                      ("goedeme-ransac", "{} {} {} {} {} {} {t}"), ("goedeme-ekf", "{} {} {} {} {} {} {t}"),
                      ("alv", "{} {} {} {} {} {} {t}"), ("predsearch", "{} {} {} {} {} {} {t}"),
                      ("grad-aw", "{} {} {} {} {} {} {t}"), ("grad-nw", "{} {} {} {} {} {} {t}"),
                      ("grad-kw", "{} {} {} {} {} {} {t}"), ("rigid", "{} {} - - - {} {t}"),
                      ("did", "{} {} {} {} {} {} {t}"), ("mfdid", "{} {} {} {} {} {} {t}"), ("warping", "{} {} {} {} {} {} {t}"),
                      ("minwarping", "{} {} {} {} {} {} {t}")]:
    labels = [c for tok, c in zip(cells.split(), ["cells", "failed", "aae", "median", "p90", "rr", "ms"]) if tok == "{}"]
    fig("eval.field.g_4_8." + method, "g_4_8 %s %s" % (method, cells), "field.g_4_8", same(), labels=labels)
fig("eval.field.g_4_8.plots", "wrote field.csv, field.json and {} plot files", "field.g_4_8", same())
def did_by_distance(r):
    rows = [x for x in r.csv("field.csv") if x["method"] == "did"]
    hx, hy = -1.35 + 4 * 0.3, -2.4 + 8 * 0.3
    dist = lambda x: math.hypot(float(x["x_m"]) - hx, float(x["y_m"]) - hy)
    near = [float(x["error_deg"]) for x in rows if dist(x) < 0.9]
    far = [float(x["error_deg"]) for x in rows if dist(x) > 1.35]
    return [len(near), sum(near) / len(near), len(far), sum(far) / len(far)]


fig("eval.field.did-near-far",
    "its AAE over the {} cells within 0.9 m of home is {} degrees, but over the {} cells beyond 1.35 m it is {}",
    "field.g_4_8", from_result(did_by_distance), labels=["near_cells", "near_aae", "far_cells", "far_aae"],
    why="README rounding; g_4_8 is at (-0.15, 0.0) on the room-panorama grid (origin -1.35, -2.4, spacing 0.3)")

run("field.catchment", "fast", "field", "{src}/datasets/room-panorama", "--home", "g_5_8,g_0_0", "--method",
    "alv,argyros,did,mfdid,warping,minwarping", "--catchment", "--out", "c.csv", "--threads", "{threads}")
for home in ["g_5_8", "g_0_0"]:
    for method in ["alv", "argyros", "did", "mfdid", "warping", "minwarping"]:
        fig("eval.field.catchment.%s.%s" % (home, method), "%s %s {} {} {} {} {} {} {t} {} {}" % (home, method),
            "field.catchment", same(), labels=["cells", "failed", "aae", "median", "p90", "rr", "catchment_cells",
                                               "catchment_m2"])
run("field.g_0_0", "fast", "field", "{src}/datasets/room-panorama", "--home", "g_0_0", "--method", "all",
    "--out", "field.csv", "--threads", "{threads}")


def field_summary(r, method):
    return next(s for s in r.json("field.json")["summaries"] if s["method"] == method)


fig("eval.field.corner-g_0_0",
    "ALV {} degrees AAE with a return ratio of {}, argyros {}, Gradient-NW {} ({} of {} cells fail)", "field.g_0_0",
    from_result(lambda r: [field_summary(r, "alv")["aae_mean_deg"], field_summary(r, "alv")["return_ratio"],
                           field_summary(r, "argyros")["return_ratio"], field_summary(r, "grad-nw")["return_ratio"],
                           integer(field_summary(r, "grad-nw")["failed"]), integer(field_summary(r, "grad-nw")["cells"])]),
    labels=["alv_aae", "alv_rr", "argyros_rr", "grad-nw_rr", "failed", "cells"])

# -- Playback: the lab example (home 1.5 m behind) ----------------------------------------------
PLAYBACK = ["playback", "--world", "lab", "--home", "0,0,0", "--start", "1.5,0,0", "--out", "run",
            "--threads", "{threads}"]
run("playback.rhsv", "fast", *PLAYBACK, "--method", "rhsv", "--preset", "table-4.1")
run("playback.hsv", "fast", *PLAYBACK, "--method", "hsv", "--preset", "table-4.1")
run("playback.rhsv.printed", "fast", *PLAYBACK, "--method", "rhsv", "--preset", "table-4.1-printed")
fig("eval.playback.example",
    "playback rhsv in world lab (seed {}): stop-rule, reached home ({} m from home, radius {} m) after {} steps "
    "final error {} m (start {} m), path {} m, collisions {} time {t} s (initial matching {t} ms)",
    "playback.rhsv", same(), labels=["seed", "final_m", "radius_m", "steps", "final_error_m", "start_m", "path_m",
                                     "collisions"])
fig("eval.playback.hsv-behind", "(HSV: {} m in {} steps;", "playback.hsv",
    from_result(lambda r: [r.json("run/run.json")["final_error_m"], integer(r.json("run/run.json")["steps"])]),
    labels=["final_m", "steps"])
fig("eval.playback.reverses", "`drive_m` < {} in every step", ("playback.rhsv", "playback.hsv"),
    from_result(lambda rs: [max(float(row["drive_m"]) for r in rs for row in r.csv("run/trajectory.csv"))]),
    relation="lt", why="every step of both runs drives backwards")
fig("eval.playback.printed-stop-rule", "from here it stops after one step, {} m from home", "playback.rhsv.printed",
    from_result(lambda r: [r.json("run/run.json")["final_error_m"]]))

# -- Whole-image methods: compass errors (psi) and route following ---------------------------
PSI = ["field", "{src}/datasets/room-panorama", "--home", "g_4_8", "--method", "alv,mfdid,warping,minwarping",
       "--compass-error", "--out", "psi.csv", "--threads", "{threads}"]
run("field.psi", "fast", *PSI)
run("field.psi.rotated", "fast", *PSI, "--rotate-views")
run("field.psi.no-compass", "fast", *PSI, "--rotate-views", "--ignore-compass")


def psi_row(r, method):
    s = field_summary_of(r, "psi.json", method)
    return [s["aae_mean_deg"], s["compass_error_mean_deg"], s["compass_error_median_deg"]]


def field_summary_of(r, name, method):
    return next(s for s in r.json(name)["summaries"] if s["method"] == method)


for method in ("alv", "mfdid", "warping", "minwarping"):
    fig("holistic.psi." + method, "| `%s` | {} | {} | {} | {} | {} | {} |" % method, ("field.psi", "field.psi.rotated"),
        from_result(lambda rs, m=method: psi_row(rs[0], m) + psi_row(rs[1], m)),
        labels=["aae", "psi_mean", "psi_median", "rot_aae", "rot_psi_mean", "rot_psi_median"])
fig("holistic.psi.no-compass",
    "`alv` has no compass and fails at all {} cells, and `mfdid` aligns by the RIDF instead: its ψ rises to a mean "
    "of {} degrees and its AAE to {}", "field.psi.no-compass",
    from_result(lambda r: [field_summary_of(r, "psi.json", "alv")["failed"],
                           field_summary_of(r, "psi.json", "mfdid")["compass_error_mean_deg"],
                           field_summary_of(r, "psi.json", "mfdid")["aae_mean_deg"]]),
    labels=["alv_failed", "mfdid_psi", "mfdid_aae"])


def minwarping_wrong(r):
    rows = [x for x in r.csv("psi.csv") if x["method"] == "minwarping"]
    wrong = [x for x in rows if float(x["compass_error_deg"]) > 20]
    ends = [x for x in wrong if int(x["j"]) <= 3 or int(x["j"]) >= 13]
    errors = sorted(float(x["error_deg"]) for x in wrong)
    mid = len(errors) // 2
    median = errors[mid] if len(errors) % 2 else 0.5 * (errors[mid - 1] + errors[mid])
    return [len(wrong), len(rows), min(float(x["compass_error_deg"]) for x in wrong),
            max(float(x["compass_error_deg"]) for x in wrong), len(ends), median]


fig("holistic.psi.minwarping-far",
    "at {} of the {} cells it is wrong by {} to {} degrees, {} of them in the four rows at either end of the grid "
    "(1.5 to 2.4 m from home). Its home direction at those cells is off by a median of {} degrees",
    "field.psi", from_result(minwarping_wrong),
    labels=["wrong", "cells", "min_deg", "max_deg", "at_ends", "direction_median"],
    why="README rounding; 'wrong' is a compass error above 20 degrees")
run("route.bob", "fast", "route", "{data}/bob-example_route", "--rotate-queries", "--json", shared=True)
fig("holistic.route.bob",
    "and the mean heading error is {} degrees (largest {})", "route.bob",
    from_result(lambda r: (lambda j: [j["mean_heading_error_deg"], j["max_heading_error_deg"]])(json.loads(r.stdout))),
    labels=["mean_deg", "max_deg"])
fig("holistic.route.bob-neighbour", "Each query matches its {} cm neighbour", "route.bob",
    from_result(lambda r: [100 * max(q["match_distance_m"] for q in json.loads(r.stdout)["results"])]),
    why="README rounding of the largest match distance in cm")
for key, world, waypoints, start in [("field", "field", "-3,-3;2,-3;2,1", "-3,-2.75,35"),
                                     ("room", "room-grid", "-1,-2;1,-2;1,2;-1,2", "-0.9,-1.9,-60")]:
    run("route." + key, "fast", "route", "--world", world, "--waypoints", waypoints, "--start", start, "--out", "run",
        "--threads", "{threads}")
    fig("holistic.route." + key,
        '| `route --world %s --waypoints "%s" --start %s --out run` | end-reached in {} steps, mean {} m from the '
        "route (max {} m) |" % (world, waypoints, start), "route." + key,
        from_result(lambda r: (lambda j: [integer(j["steps"]), j["mean_route_distance_m"], j["max_route_distance_m"]]
                               if j["stop_reason"] == "end-reached" else [None, None, None])(r.json("run/run.json"))),
        labels=["steps", "mean_m", "max_m"])

# -- holistic-sweep: whole-image against correspondence methods over light (and width) ---------
run("sweep.288", "slow", "experiment", "holistic-sweep", "--widths", "288", "--threads", "{threads}", "--out", "out",
    "-q")
run("sweep.72", "fast", "experiment", "holistic-sweep", "--widths", "72", "--lights", "none", "--threads",
    "{threads}", "--out", "out", "-q")


def sweep_row(r, method, light):
    row = next(x for x in r.csv("out/holistic-sweep.csv") if x["method"] == method and x["light"] == light)
    return [row["aae_deg"] or None, row["return_ratio"]]


for method in ("argyros", "alv", "did", "mfdid", "warping", "minwarping"):
    fig("experiment.holistic-sweep." + method, "| `%s` | {} ({}) | {} ({}) | {} ({}) | {} ({}) | {} ({}) |" % method,
        "sweep.288",
        from_result(lambda r, m=method: sum((sweep_row(r, m, l) for l in ("none", "dim", "bright", "gamma", "side")),
                                            [])),
        labels=[x for l in ("none", "dim", "bright", "gamma", "side") for x in (l + "_aae", l + "_rr")])
fig("experiment.holistic-sweep.72",
    "and `argyros` and `alv` fail at every cell, while the whole-image methods still work (warping {} degrees, "
    "MinWarping {} in the unchanged light)", "sweep.72",
    from_result(lambda r: [sweep_row(r, "warping", "none")[0], sweep_row(r, "minwarping", "none")[0]]
                if all(x["aae_deg"] == "" for x in r.csv("out/holistic-sweep.csv") if x["method"] in ("argyros", "alv"))
                else [None, None]),
    labels=["warping", "minwarping"], why="README rounding; only when argyros and alv have no direction anywhere")

# -- Data formats: import_test's measured SGBM depth and unwrapping ----------------------------
gtest("import.sgbm", "fast", "import_test", "ImportStereo.SgbmDepthMatchesSimulatorTruth")
fig("formats.sgbm",
    "SGBM depth of a simulated {} x {} stereo pair (baseline {} m) has a median relative error of {} % with {} % "
    "of pixels valid", "import.sgbm",
    from_result(lambda r: (lambda v: v[:3] + [100 * to_float(v[3]), 100 * to_float(v[4])])(rx_values(
        r.stdout, r"SGBM on simulated stereo \((\d+)x(\d+), baseline " + N + r" m\): median relative depth error " + N +
        ", valid fraction " + N))),
    labels=["width", "height", "baseline_m", "error_%", "valid_%"])
gtest("import.omni", "fast", "import_test", "ImportOmni.UnwrappedMatchesSimulatorPanorama")
fig("formats.omni-ncc", "with normalised cross-correlation {} (asserted above 0.94)", "import.omni",
    from_result(lambda r: [min((float(x) for x in re.findall(r"unwrapped omni vs simulated panorama, pose \d+: NCC " + N,
                                                                 r.stdout)), default=None)]),
    why="README rounding of the lower of the two poses' NCC")

# -- Option defaults the README states (`hominglab-cli options`, `experiment NAME --help`) ------
run("options", "fast", "options")


def option(*names):
    def get(r, fig):
        return [rx_values(r.stdout, r"(?m)^\s*%s = (\S+)" % re.escape(n))[0] for n in names]
    return get


def default(*names):
    def get(r, fig):
        out = []
        for n in names:
            v = rx_values(r.stdout, r"(?m)^\s*--%s \S+=(\S+)" % re.escape(n))[0]
            out += v.split("x") if re.fullmatch(r"\d+x\d+", v) else [v]
        return out
    return get


for name, readme, get in [
        ("max-features", "`--max-features N` ({})", option("extractor.max_features")),
        ("ratio", "`--ratio R` ({}, the original HSV code)", option("match.ratio")),
        ("supersample", "with NxN supersampling (default {}x{})", option("simulate.supersample", "simulate.supersample")),
        ("argyros-pairs", "pairs sampled above {} with a fixed seed", option("argyros.max_pairs")),
        ("goedeme-ransac-iterations", "section IV-A ({} iterations)", option("goedeme-ransac.iterations")),
        ("predsearch", "PredSearchEDA, {} degree steps, delta {} m, D {} m",
         option("predsearch.search_step_deg", "predsearch.delta_m", "predsearch.distance_m")),
        ("gradient-k", "(eq. 3, 4), k = {} degrees", option("gradient.kernel_k_deg")),
        ("sonar-step", "(`--sonar-step`, {} m)", option("playback.sonar_step_m")),
        ("robot-radius", "(`--robot-radius`, {} m)", option("world.robot_radius_m")),
        ("step-length", "drive `--step-length` ({} m)", option("playback.step_length_m")),
        ("reach-radius", "within `--reach-radius`, {} m)", option("playback.reach_radius_m")),
        ("sonar-angular", "the paper's angular sonar clearance ({} degree valleys, {} degrees free each side)",
         option("rhsv.sonar_min_valley_width_deg", "rhsv.sonar_side_clearance_deg")),
        ("sonar-body", "(`sonar_clearance: body`, robot radius {} m plus {} m)",
         option("rhsv.sonar_robot_radius_m", "rhsv.sonar_margin_m"))]:
    fig("defaults." + name, readme, "options", get, why="an option's default, printed as the README states it")

fig("defaults.return-ratio", "counts as returned when it comes within {} spacings of home within {} (nx + ny) steps",
    "options", from_result(lambda r: [rx_values(r.stdout, r"return_ratio\.radius_m =.*\(empty: " + N + " smaller grid")[0],
                                      rx_values(r.stdout, r"return_ratio\.max_steps =.*\(empty: " + N + r" \(nx")[0]]),
    labels=["radius_spacings", "steps_per_cell"], why="the defaults as `options` states them")
fig("defaults.argyros-pairs-omni", "(up to {} of the O(N^2) pairs)", "options", option("argyros.max_pairs"))
fig("defaults.seam", "Panoramas are padded with {} wrapped columns each side", "options", option("extractor.seam_margin"))
fig("defaults.seam-share", "on panoramas the {} wrapped columns each side add {} % of pixels", "options",
    from_result(lambda r: (lambda seam, width: [seam, 200 * to_float(seam) / to_float(width)])(
        option("extractor.seam_margin")(r, None)[0], option("simulate.pano_size")(r, None)[0].split("x")[0])),
    labels=["columns", "added_%"], why="README rounding of 2 x seam_margin / the 720-column panorama")
fig("defaults.rigid-noise",
    "(along the ray {} m + {} m/m² x range², across it {} m + {} rad x range)", "options",
    from_result(lambda r: (lambda v: [v[0], v[1], v[0], math.radians(to_float(v[2]))])(
        option("rigid.noise_sigma_m", "rigid.noise_sigma_per_m2", "rigid.noise_bearing_sigma_deg")(r, None))),
    labels=["along_m", "along_per_m2", "across_m", "across_rad"])

for exp in ("rhsv-tilt", "rhsv-clutter", "omni-structure", "bon-fields"):
    run("help." + exp, "fast", "experiment", exp, "--help")
fig("defaults.rhsv-tilt.view", "world `lab`, strips of 5 x {} x {} (`--view-size`)", "help.rhsv-tilt",
    default("view-size"))
fig("defaults.rhsv-tilt.start", "start at least {} m from home and heading within {} degrees of home's",
    "help.rhsv-tilt", default("min-start-distance", "heading-spread"))
fig("defaults.rhsv-tilt.roll", "the home image rolled {} degrees (`--roll`)", "help.rhsv-tilt", default("roll"))
fig("defaults.rhsv-tilt.trials", "{} trials per condition, from near-axis starts (within {} m of the line",
    "help.rhsv-tilt", default("trials", "max-lateral"))
fig("defaults.rhsv-tilt.motion-noise", "motion noise {} % on turns and drives", "help.rhsv-tilt",
    from_result(lambda r: [100 * to_float(default("motion-noise")(r, None)[0])]))
fig("defaults.rhsv-clutter.trials", "Plain SIFT, {} trials per condition.", "help.rhsv-clutter", default("trials"))
fig("defaults.omni-structure.view", "world `lab`, {} x {} panoramas, start", "help.omni-structure",
    default("view-size"))
fig("defaults.omni-structure.spread", "start 1 to 2 m from home facing it ({} degrees spread)", "help.omni-structure",
    default("heading-spread"))
fig("defaults.omni-structure.trials", "structure-based = `goedeme-ekf`; {} trials each", "help.omni-structure",
    default("trials"))
fig("defaults.omni-structure.reach", "reached within {} m (the experiment's `--reach-radius`)",
    "help.omni-structure", default("reach-radius"))
run("bon-fields.settings", "fast", "experiment", "bon-fields", "--trials", "1", "--predsearch-trials", "0",
    "--grid-step", "5", "--methods", "alv", "--no-timings", "--threads", "1", "--out", "out", "-q")
fig("experiments.bon-fields.settings", "`bon-fields`' units are its {} settings", "bon-fields.settings",
    from_result(lambda r: [integer(len(r.csv("out/bon-fields.csv")))]),
    why="one row per setting of a one-method, one-layout run on a coarse grid (well under a second)")
fig("defaults.bon-fields.arena", "landmarks in a {} x {} m arena, {} x {} cells", ("bon-fields.settings", "help.bon-fields"),
    from_result(lambda rs: (lambda size, step: [size, size, integer(round(to_float(size) / to_float(step)) + 1),
                                                integer(round(to_float(size) / to_float(step)) + 1)])(
        rs[0].json("out/bon-fields.json")["options"]["sim"]["grid_size_m"], default("grid-step")(rs[1], None)[0])),
    labels=["x_m", "y_m", "nx", "ny"], why="the area of the run's JSON and the default --grid-step")
fig("defaults.bon-fields.layouts", "{} layouts per setting, {} of them also with the 1-degree PredSearchEDA variants",
    "help.bon-fields", default("trials", "predsearch-trials"))

# ==============================================================================================
# Slow tier: the match-quality sweeps and the papers' experiments (minutes each).

# -- Correspondences: `bench features --quality-only` (strips) and the panorama variant --------
run("bench.strip", "slow", "bench", "features", "--quality-only")
run("bench.pano", "slow", "bench", "features", "--view", "pano", "--extractors", "column-segments", "sift-upright",
    "--distances", "0.25", "0.5", "1", "--pairs", "2", "--quality-only")


def quality_rows(r):
    """{(extractor, distance, roll): (kept, correct %, unverified %)} of a bench run, as printed."""
    rows = {}
    for m in re.finditer(r"(?m)^(\S+)\s+([\d.]+)\s+(\d+)\s+\d+\s+\d+\s+(\d+)\s+([\d.]+)\s+([\d.]+)\s*$", r.stdout):
        rows[(m.group(1), float(m.group(2)), int(m.group(3)))] = (m.group(4), m.group(5), m.group(6))
    if not rows:
        raise Missing("no quality rows in the output")
    return rows


QUALITY_COLUMNS = [(0.25, 0), (0.5, 0), (1.0, 0), (2.0, 0), (0.5, 20), (2.0, 20)]
for ex in ("sift", "sift-upright", "orb", "akaze"):
    fig("features.quality." + ex, "| `%s` |" % ex + " {} ({} %) |" * 6, "bench.strip",
        from_result(lambda r, e=ex: [v for d, roll in QUALITY_COLUMNS for v in quality_rows(r)[(e, d, roll)][:2]]),
        labels=["%s%gm%s" % (k, d, "_roll" if roll else "") for d, roll in QUALITY_COLUMNS for k in ("kept@", "%@")])
fig("features.quality.unverified", "Before epipolar verification {} to {} % are correct", "bench.strip",
    from_result(lambda r: [min((v[2] for v in quality_rows(r).values()), key=to_float),
                           max((v[2] for v in quality_rows(r).values()), key=to_float)]),
    why="README rounding of the lowest and highest share over every row of the sweep")


def upright_gain(r):
    q = quality_rows(r)
    gains = [100 * (to_float(q[("sift-upright", d, 0)][0]) / to_float(q[("sift", d, 0)][0]) - 1)
             for d in (0.25, 0.5, 1.0, 2.0)]
    return [min(gains), max(gains)]


fig("features.quality.upright-gain", "Upright SIFT keeps {} to {} % more matches than SIFT on level ground",
    "bench.strip", from_result(upright_gain), margin=2.5,
    why="the README rounds the range to 5 % (measured 16 to 34 %): half of that")


def pano_range(r, extractor, roll, column):
    vals = [v[column] for (e, d, ro), v in quality_rows(r).items() if e == extractor and ro == roll]
    return [min(vals, key=to_float), max(vals, key=to_float)]


fig("features.quality.pano",
    "keep {} to {} matches per pair, {} to {} % correct ({} to {} % before verification), against {} to {} at {} % "
    "for upright SIFT; under 20 degrees of roll they collapse ({} to {} matches, {} to {} % correct)",
    "bench.pano",
    from_result(lambda r: pano_range(r, "column-segments", 0, 0) + pano_range(r, "column-segments", 0, 1) +
                pano_range(r, "column-segments", 0, 2) + pano_range(r, "sift-upright", 0, 0) +
                pano_range(r, "sift-upright", 0, 1)[:1] + pano_range(r, "column-segments", 20, 0) +
                pano_range(r, "column-segments", 20, 1)),
    labels=["cs_kept_min", "cs_kept_max", "cs_%_min", "cs_%_max", "cs_unverified_min", "cs_unverified_max",
            "up_kept_min", "up_kept_max", "up_%_min", "cs_roll_kept_min", "cs_roll_kept_max", "cs_roll_%_min",
            "cs_roll_%_max"])
fig("features.quality.pano-upright-roll", "Upright SIFT keeps {} to {} at {} % or better", "bench.pano",
    from_result(lambda r: pano_range(r, "sift-upright", 20, 0) + pano_range(r, "sift-upright", 20, 1)[:1]),
    labels=["kept_min", "kept_max", "%_min"])

# -- The papers' experiments: rhsv-tilt (plain SIFT, the default) and with upright SIFT ---------
EXP = ["--out", "out", "--threads", "{threads}", "-q"]
run("rhsv-tilt", "slow", "experiment", "rhsv-tilt", *EXP)
run("rhsv-tilt.upright", "slow", "experiment", "rhsv-tilt", "--features", "sift-upright", *EXP)


def exp_json(r, name):
    return r.json("out/%s.json" % name)


def summary(j, condition, part=None):
    s = (j[part] if part else j)["summaries"][condition]
    return s


def welch(j, a, b, part=None):
    tests = (j[part] if part else j)["tests"]
    return next(t for t in tests if t["a"] == a and t["b"] == b)


def table_row(j, condition, paper=True, collided=False):
    s = summary(j, condition)
    out = [s["error_mm"]["mean"]]
    if paper:
        out.append(j["paper"]["conditions"][condition]["mean_error_mm"])
    out.append(s["error_variance_over_n_mm2"])
    if paper:
        out.append(j["paper"]["conditions"][condition]["variance_error_mm2"])
    out.append(s["error_variance_mm2"])
    if collided:
        out += [integer(s["collided_trials"]), integer(s["trials"]), integer(s["reached"])]
    else:
        out += [integer(s["reached"]), integer(s["trials"])]
    return out


TILT_ROWS = [("HSV, level home", "hsv-level"), ("HSV, rolled home", "hsv-rolled"), ("RHSV, rolled home", "rhsv-rolled")]
for title, cond in TILT_ROWS:
    fig("experiments.rhsv-tilt." + cond, "| %s | {} ({}) | {} ({}) | {} | {} of {} |" % title, "rhsv-tilt",
        from_result(lambda r, c=cond: table_row(exp_json(r, "rhsv-tilt"), c)),
        labels=["mean_mm", "paper_mm", "var_n", "paper_var_n", "s2", "reached", "trials"])
    fig("experiments.rhsv-tilt.%s-any" % cond, "| %s, any | {} | {} | {} | {} of {} |" % title, "rhsv-tilt",
        from_result(lambda r, c=cond: table_row(exp_json(r, "rhsv-tilt"), c + "-any", paper=False)),
        labels=["mean_mm", "var_n", "s2", "reached", "trials"])
fig("experiments.rhsv-tilt.welch",
    "Welch's test, level against rolled HSV: p = {} near the axis, {} from anywhere (paper {}). Rolled HSV against "
    "RHSV: p = {} and {} (paper {})", "rhsv-tilt",
    from_result(lambda r: (lambda j: [welch(j, "hsv-level", "hsv-rolled")["p"], welch(j, "hsv-level-any", "hsv-rolled-any")["p"],
                                      welch(j, "hsv-level", "hsv-rolled")["paper_p"],
                                      welch(j, "hsv-rolled", "rhsv-rolled")["p"],
                                      welch(j, "hsv-rolled-any", "rhsv-rolled-any")["p"],
                                      welch(j, "hsv-rolled", "rhsv-rolled")["paper_p"]])(exp_json(r, "rhsv-tilt"))),
    labels=["level_rolled", "level_rolled_any", "paper", "rolled_rhsv", "rolled_rhsv_any", "paper"])
fig("experiments.rhsv-tilt.paper-trials",
    "The paper's {} trials (the report's second table, the first 10 of each condition) give {}, {} and {} mm, with "
    "p {} and {}", "rhsv-tilt",
    from_result(lambda r: (lambda j: [integer(j["paper_trials"]["trials"])] +
                           [summary(j, c, "paper_trials")["error_mm"]["mean"] for _, c in TILT_ROWS] +
                           [welch(j, "hsv-level", "hsv-rolled", "paper_trials")["p"],
                            welch(j, "hsv-rolled", "rhsv-rolled", "paper_trials")["p"]])(exp_json(r, "rhsv-tilt"))),
    labels=["trials", "hsv_level", "hsv_rolled", "rhsv_rolled", "p_level_rolled", "p_rolled_rhsv"])
fig("experiments.rhsv-tilt.matches", "With plain SIFT the rolled view keeps most of its matches: {} per step against {} "
    "from a level home", "rhsv-tilt",
    from_result(lambda r: (lambda j: [summary(j, "hsv-rolled")["mean_matches"],
                                      summary(j, "hsv-level")["mean_matches"]])(exp_json(r, "rhsv-tilt"))),
    labels=["rolled", "level"], why="README rounding of the near-axis conditions' mean matches per step")
fig("experiments.rhsv-tilt.upright",
    "the near-axis errors are {}, {} and {} mm, and {}, {} and {} of {} trials reach home. Level against rolled gives "
    "p = {}; rolled HSV against RHSV gives p = {}. From anywhere the errors are {}, {} and {} mm.", "rhsv-tilt.upright",
    from_result(lambda r: (lambda j: [summary(j, c)["error_mm"]["mean"] for _, c in TILT_ROWS] +
                           [integer(summary(j, c)["reached"]) for _, c in TILT_ROWS] +
                           [integer(summary(j, "hsv-level")["trials"]),
                            welch(j, "hsv-level", "hsv-rolled")["p"], welch(j, "hsv-rolled", "rhsv-rolled")["p"]] +
                           [summary(j, c + "-any")["error_mm"]["mean"] for _, c in TILT_ROWS])(
        exp_json(r, "rhsv-tilt"))),
    labels=["hsv_level", "hsv_rolled", "rhsv_rolled", "reached_level", "reached_rolled", "reached_rhsv", "trials",
            "p_level_rolled", "p_rolled_rhsv", "any_level", "any_rolled", "any_rhsv"])
fig("experiments.rhsv-tilt.upright-matches", "With upright SIFT the rolled home keeps {} matches against {}.",
    "rhsv-tilt.upright",
    from_result(lambda r: (lambda j: [summary(j, "hsv-rolled")["mean_matches"],
                                      summary(j, "hsv-level")["mean_matches"]])(exp_json(r, "rhsv-tilt"))),
    labels=["rolled", "level"])
fig("experiments.rhsv-tilt.upright-first-10",
    "Today's upright run repeats the same 10 trials (the first 10 near-axis ones), seeds and poses: HSV {}, RHSV {} mm", "rhsv-tilt.upright",
    from_result(lambda r: (lambda j: [summary(j, "hsv-rolled", "paper_trials")["error_mm"]["mean"],
                                      summary(j, "rhsv-rolled", "paper_trials")["error_mm"]["mean"]])(
        exp_json(r, "rhsv-tilt"))),
    labels=["hsv_rolled", "rhsv_rolled"],
    why="README rounding; the upright run's first 10 near-axis trials of the rolled conditions (the report's "
        "second table), although the README's paragraph speaks of arbitrary starts")
fig("experiments.rhsv-tilt.tilt-bias", "The rolled home view biases eq. 3's rotation by only {} degrees.",
    "rhsv.tilt", from_result(lambda r: rx_values(r.stdout, TILT)[1:2]))
fig("experiments.rhsv-tilt.tilt-bias-rhsv", "RHSV's levelling makes it {}.", "rhsv.tilt",
    from_result(lambda r: [to_float(rx_values(r.stdout, TILT)[2])]), abs_tol=1e-12,
    why="zero to double precision: the README's 2e-15 is rounding noise")

# -- rhsv-clutter (plain SIFT) and with upright SIFT -------------------------------------------
run("rhsv-clutter", "slow", "experiment", "rhsv-clutter", *EXP)
run("rhsv-clutter.upright", "slow", "experiment", "rhsv-clutter", "--features", "sift-upright", *EXP)
CLUTTER_ROWS = [("HSV", "hsv"), ("RHSV, angular clearance", "rhsv"), ("RHSV, body clearance", "rhsv-body")]
for title, cond in CLUTTER_ROWS:
    fig("experiments.rhsv-clutter." + cond, "| %s | {} ({}) | {} ({}) | {} | {} of {} | {} |" % title, "rhsv-clutter",
        from_result(lambda r, c=cond: table_row(exp_json(r, "rhsv-clutter"), c, collided=True)),
        labels=["mean_mm", "paper_mm", "var_n", "paper_var_n", "s2", "collided", "trials", "reached"])
fig("experiments.rhsv-clutter.welch",
    "Welch's test, HSV against RHSV: p = {} with the angular clearance, {} with the body clearance (paper {})",
    "rhsv-clutter",
    from_result(lambda r: (lambda j: [welch(j, "hsv", "rhsv")["p"], welch(j, "hsv", "rhsv-body")["p"],
                                      welch(j, "hsv", "rhsv-body")["paper_p"]])(exp_json(r, "rhsv-clutter"))),
    labels=["angular", "body", "paper"])


def trial_rows(r, name, condition):
    rows = [x for x in r.csv("out/%s.csv" % name) if x["condition"] == condition]
    if not rows:
        raise Missing("no trials of %s in %s.csv" % (condition, name))
    return rows


def clutter_collisions(r):
    hits = [x for x in trial_rows(r, "rhsv-clutter", "rhsv") if int(x["collisions"]) > 0]
    xs, ys = [float(x["final_x_m"]) for x in hits], [abs(float(x["final_y_m"])) for x in hits]
    return [min(xs), max(xs), min(ys), max(ys)]


def body_stops(r):
    rows = trial_rows(r, "rhsv-clutter", "rhsv-body")
    reasons = sorted(set(x["stop_reason"] for x in rows))
    if reasons != ["stop-rule"]:
        raise Missing("body-clearance runs stopped by %s, not only by the stop rule" % ", ".join(reasons))
    errors = [float(x["error_mm"]) / 1000 for x in rows]
    beside = sorted(abs(float(x["final_y_m"])) for x in rows)[1:]  # all but the one in the corridor
    return [min(errors), max(errors), min(beside), max(beside)]


fig("experiments.rhsv-clutter.collisions", "(robot centre at x {} to {}, |y| {} to {})", "rhsv-clutter",
    from_result(clutter_collisions), labels=["x_min", "x_max", "|y|_min", "|y|_max"],
    why="README rounding; where the angular-clearance runs collided (a collision ends the run there)")
fig("experiments.rhsv-clutter.body-stops",
    "All ten body-clearance runs stop by the stop rule {} to {} m from home. Nine stop beside it, at |y| {} to {}",
    "rhsv-clutter", from_result(body_stops), labels=["error_min_m", "error_max_m", "|y|_min", "|y|_max"],
    why="README rounding; every run must stop by the stop rule; |y| of all but the innermost end")
fig("experiments.rhsv-clutter.home-area", "just past the west screen's end, against home's |y| <= {};", "rhsv-clutter",
    from_result(lambda r: [max(abs(float(x["home_y_m"])) for x in trial_rows(r, "rhsv-clutter", "rhsv-body"))]),
    relation="le", why="every home lies within the README's bound (up to its rounding)")
fig("experiments.rhsv-clutter.upright", "With upright SIFT the table reads {}, {} and {} mm, with {}, {} and {} collisions.",
    "rhsv-clutter.upright",
    from_result(lambda r: (lambda j: [summary(j, c)["error_mm"]["mean"] for _, c in CLUTTER_ROWS] +
                           [integer(summary(j, c)["collided_trials"]) for _, c in CLUTTER_ROWS])(
        exp_json(r, "rhsv-clutter"))),
    labels=["hsv", "rhsv", "rhsv_body", "collided_hsv", "collided_rhsv", "collided_rhsv_body"],
    why="README rounding; collisions counted as trials that collided, as in the table")

# -- omni-structure -----------------------------------------------------------------------------
run("omni-structure", "slow", "experiment", "omni-structure", *EXP)
fig("experiments.omni-structure.error", "| final error, mm (variance) | {} ({}) | {} ({}) |", "omni-structure",
    from_result(lambda r: (lambda j: [v for c in ("structureless", "structure-based")
                                      for v in (summary(j, c)["error_mm"]["mean"], summary(j, c)["error_variance_mm2"])])(
        exp_json(r, "omni-structure"))),
    labels=["structureless_mm", "structureless_s2", "structure_mm", "structure_s2"])
fig("experiments.omni-structure.reached", "`--reach-radius`) | {} of {} | {} of {} |", "omni-structure",
    from_result(lambda r: (lambda j: [integer(summary(j, c)[k]) for c in ("structureless", "structure-based")
                                      for k in ("reached", "trials")])(exp_json(r, "omni-structure"))),
    labels=["structureless", "trials", "structure", "trials"])
fig("experiments.omni-structure.welch", "Welch p on the errors {}, on the per-cycle times {t}.", "omni-structure",
    from_result(lambda r: [welch(exp_json(r, "omni-structure"), "structureless", "structure-based")["p"]]))
fig("experiments.omni-structure.paper", "KLT excluded | {t} ms | {t} ms | {} ms vs {} ms |", "omni-structure",
    from_result(lambda r: (lambda p: [p["per_update_ms"]["structureless"], p["per_update_ms"]["structure-based"]])(
        exp_json(r, "omni-structure")["paper"])), labels=["structureless", "structure"],
    why="the paper's numbers as the experiment's JSON records them")
fig("experiments.omni-structure.paper-initial", "| initial wide-baseline matching | {t} ms | {t} ms | {} ms (800 MHz",
    "omni-structure", from_result(lambda r: [exp_json(r, "omni-structure")["paper"]["initial_ms"]]),
    why="the paper's number as the experiment's JSON records it")
fig("experiments.omni-structure.paper-ratio", "(the paper: {} times)", "omni-structure",
    from_result(lambda r: [exp_json(r, "omni-structure")["paper"]["ratio"]]),
    why="the paper's ratio as the experiment's JSON records it")

# -- bon-fields at test size: the README's 7 settings of the 29, each exactly as in the full run.
# A setting's layouts are seeded by (seed, sweep, value, layout) only, and a setting is the
# experiment's unit, so `--shard K/N` over chosen `--sweeps` runs just those settings and gives
# the full run's numbers bit for bit (README rounding is the whole tolerance). Split by method so
# that CI can take the cheap part: ALV and the gradient methods on 400 layouts per setting
# (about 1/5 of the full run's time), and PredSearchEDA's two costs on their 20 layouts (the rest).
BON_SHARDS = [("a", ["--sweeps", "compass", "--shard", "1/6"]),  # compass 0 and 16, variance reading
              ("b", ["--sweeps", "wrong,wrong-compass10", "--shard", "8/8"]),  # 50 % wrong, without and with compass
              ("c", ["--sweeps", "compass,wrong-compass10", "--compass-reading", "sd", "--shard", "7/8"])]
BON_GROUPS = {"gradient": "alv,grad-aw,grad-nw,grad-kw", "predsearch": "predsearch,predsearch-abs"}
for group, methods in BON_GROUPS.items():
    for shard, args in BON_SHARDS:
        run("bon-fields.%s.%s" % (group, shard), "slow", "experiment", "bon-fields", "--methods", methods, *args, *EXP)
BON_UNIT_COLUMNS = ["method", "sweep", "variable", "value", "trials"] + [
    "%s_%s" % (s, k) for s in ("ideal", "pair", "target") for k in ("n", "mean", "sd", "median", "p90", "min", "max")] + [
    "return_ratio", "failed_share", "seconds", "vectors", "setting_seconds"]


def bon_rows(r):
    """{(sweep, variable, value, method): row} of the settings a bon-fields shard file holds."""
    if getattr(r, "bon_rows", None) is not None:
        return r.bon_rows
    files = glob.glob(os.path.join(r.folder, "out", "bon-fields-shard-*.json"))
    if len(files) != 1:
        raise Missing("%d bon-fields shard files written (expected 1)" % len(files))
    with open(files[0]) as f:
        units = json.load(f)["units"]
    rows = {}
    for text in units.values():
        for line in csv.reader(io.StringIO(text)):
            if line:
                row = dict(zip(BON_UNIT_COLUMNS, line))
                rows[(row["sweep"], row["variable"], float(row["value"]), row["method"])] = row
    r.bon_rows = rows
    return rows


def bon_value(r, sweep, variable, value, method, column):
    return float(bon_rows(r)[(sweep, variable, float(value), method)][column])


BON_ROWS = [  # README row title, shard, sweep, variable, value
    ("25 landmarks, no errors", "a", "compass", "compass_variance_deg2", 0),
    ("compass noise variance 16 deg^2 (sd 4 deg)", "a", "compass", "compass_variance_deg2", 16),
    ("compass noise sd 16 deg", "c", "compass", "compass_sd_deg", 16),
    ("50 % wrong correspondences", "b", "wrong", "wrong_percent", 50),
    ("compass variance 10 deg^2 (sd 3.2) + 50 % wrong (Fig. 4-C)", "b", "wrong-compass10", "wrong_percent", 50),
    ("compass sd 10 deg + 50 % wrong", "c", "wrong-compass10", "wrong_percent", 50)]
for n, (title, shard, sweep, variable, value) in enumerate(BON_ROWS):
    for group, methods in BON_GROUPS.items():
        cells = "{} | {} | {} | {} | {t} | {t} |" if group == "gradient" else "{t} | {t} | {t} | {t} | {} | {} |"
        fig("experiments.bon-fields.%s.%d" % (group, n + 1), "| %s | %s" % (title, cells),
            "bon-fields.%s.%s" % (group, shard),
            from_result(lambda r, s=sweep, v=variable, x=value, ms=methods:
                        [bon_value(r, s, v, x, m, "ideal_mean") for m in ms.split(",")]),
            labels=methods.split(","),
            why="README rounding; the full run's own layouts (exact), mean difference to the ideal field")


def leaders_targets(r):
    """Gradient-NW's and ALV's errors, the range of the leaders' (NW, KW) and ALV's targets."""
    def at(m, c):
        return bon_value(r, "wrong-compass10", "wrong_percent", 50, m, c)
    leaders = [at(m, "target_median") for m in ("grad-nw", "grad-kw")]
    return [at("grad-nw", "ideal_mean"), at("alv", "ideal_mean"), min(leaders), max(leaders),
            at("alv", "target_median")]


fig("experiments.bon-fields.gradient.fig4c-variance",
    "lead clearly ({} degrees against ALV's {}; implied targets {} to {} m from home against {} m)",
    "bon-fields.gradient.b", from_result(leaders_targets),
    labels=["grad-nw_deg", "alv_deg", "leaders_target_min_m", "leaders_target_max_m", "alv_target_m"],
    why="README rounding; Gradient-NW stands for the leaders' error, their targets as the range of "
        "the summary's medians (Gradient-NW, Gradient-KW)")
fig("experiments.bon-fields.gradient.fig4c-sd", "they only tie Online-ALV ({} against {}; targets {} m against {} m)",
    "bon-fields.gradient.c",
    from_result(lambda r: [bon_value(r, "wrong-compass10", "wrong_percent", 50, m, c) for m, c in
                           (("grad-nw", "ideal_mean"), ("alv", "ideal_mean"), ("grad-nw", "target_median"),
                            ("alv", "target_median"))]),
    labels=["grad-nw_deg", "alv_deg", "grad-nw_target_m", "alv_target_m"],
    why="README rounding; Gradient-NW stands for the leaders, implied targets as the summary's medians")


# ----------------------------------------------------------------------------------------------
# Main


def fmt(v):
    if isinstance(v, str):
        return v
    if v == 0:
        return "0"
    return "%.6g" % v


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", help="hominglab-cli executable")
    ap.add_argument("--source", help="source root (README.md, datasets/)")
    ap.add_argument("--build", help="build folder (test programs under tests/*/)")
    ap.add_argument("--bin", action="append", default=[], metavar="NAME=PATH", help="a test program's path")
    ap.add_argument("--tier", choices=["fast", "slow", "all"], default="fast")
    ap.add_argument("--only", help="comma-separated figure ids or id prefixes (any tier)")
    ap.add_argument("--list", action="store_true", help="print the table of figures and exit")
    ap.add_argument("--threads", type=int, default=2, help="--threads of the batch commands (default 2)")
    ap.add_argument("--keep", help="write the runs' outputs here and keep them (default: a temporary folder)")
    ap.add_argument("--reuse", action="store_true",
                    help="with --keep: reuse a run's saved output when its command is unchanged (to work on the table)")
    ap.add_argument("--readme", help="README to check (default SOURCE/README.md)")
    args = ap.parse_args()

    def tier_of(f):
        keys = f.run if isinstance(f.run, tuple) else (f.run,)
        return "slow" if any(RUNS[k].tier == "slow" for k in keys) else "fast"

    if args.only:
        wanted = [w.strip() for w in args.only.split(",") if w.strip()]
        selected = [f for f in FIGURES if any(f.id == w or f.id.startswith(w + ".") or
                                              (w.endswith("*") and f.id.startswith(w[:-1])) for w in wanted)]
        if not selected:
            ap.error("--only %s selects no figure (see --list)" % args.only)
    else:
        selected = [f for f in FIGURES if args.tier == "all" or tier_of(f) == args.tier]

    if args.list:
        for f in selected:
            keys = f.run if isinstance(f.run, tuple) else (f.run,)
            print("%-40s %-5s %s" % (f.id, tier_of(f), "; ".join(RUNS[k].describe() for k in keys)))
            print("%-40s       README: %s" % ("", normalise(f.readme)))
            tol = ("abs %g" % f.abs_tol) if f.abs_tol is not None else (
                "rounding" + (" + %g" % f.margin if f.margin else ""))
            print("%-40s       tolerance: %s (%s)" % ("", tol if f.relation == "approx" else f.relation, f.why))
        return 0
    if not args.cli or not args.source:
        ap.error("--cli and --source are required")
    if args.reuse and not args.keep:
        ap.error("--reuse needs --keep DIR")

    readme_path = args.readme or os.path.join(args.source, "README.md")
    with open(readme_path, encoding="utf-8") as fh:
        readme = fh.read()

    failures = 0
    # Every anchor of the other tiers must still be found once: a reworded README shows in the
    # fast run too, without running the slow commands.
    if not args.only:
        for f in FIGURES:
            if f in selected:
                continue
            try:
                template_values(f.readme, readme, "README.md")
            except Missing as e:
                print("FAIL %s (%s tier, anchor only): %s" % (f.id, tier_of(f), e))
                failures += 1

    tmp = os.path.abspath(args.keep) if args.keep else tempfile.mkdtemp(prefix="readme_figures.")
    os.makedirs(tmp, exist_ok=True)
    env = Env(args, tmp)
    start = time.monotonic()
    rows = []
    skipped = 0
    try:
        for f in selected:
            try:
                want = template_values(f.readme, readme, "README.md")
            except Missing as e:
                rows.append((f.id, "-", "-", "-", "FAIL anchor: %s" % e))
                failures += 1
                continue
            keys = f.run if isinstance(f.run, tuple) else (f.run,)
            results = [execute(k, RUNS[k], env) for k in keys]
            r = next((x for x in results if isinstance(x, Exception)), None)
            if r is None:
                r = results[0] if len(results) == 1 else results
            if isinstance(r, Skipped):
                rows.append((f.id, " ".join(want), "-", "-", "skipped: %s" % r))
                skipped += 1
                continue
            try:
                if isinstance(r, Exception):
                    raise r
                got = f.get(r, f)
                if len(got) != len(want):
                    raise Missing("%d values regenerated for %d in the README" % (len(got), len(want)))
            except (Missing, KeyError, ValueError, TypeError, IndexError, json.JSONDecodeError) as e:
                rows.append((f.id, " ".join(want), "-", "-", "FAIL: %s: %s" % (type(e).__name__, e)))
                failures += 1
                continue
            labels = f.labels or ([""] if len(want) == 1 else [str(i + 1) for i in range(len(want))])
            for label, w, g in zip(labels, want, got):
                ok, tol = compare(f, w, g)
                name = f.id + ("[%s]" % label if label else "")
                shown = {"lt": "< README", "le": "<= README"}.get(f.relation, "%.3g" % tol if tol else "0")
                rows.append((name, w, fmt(g), shown, "ok" if ok else "FAIL"))
                failures += 0 if ok else 1
    finally:
        if not args.keep:
            shutil.rmtree(tmp, ignore_errors=True)

    width = max([len(r[0]) for r in rows] + [10])
    print("\n%-*s %12s %14s %10s  %s" % (width, "figure", "README", "regenerated", "tolerance", "result"))
    for r in rows:
        print("%-*s %12s %14s %10s  %s" % (width, r[0], r[1], r[2], r[3], r[4]))
    runs_done = [(k, v.result) for k, v in RUNS.items() if isinstance(v.result, Result)]
    print("\n%d values checked, %d failed, %d figures skipped; %d runs in %.1f s (%s)" % (
        sum(1 for r in rows if r[4] in ("ok", "FAIL")), failures, skipped, len(runs_done),
        time.monotonic() - start, ", ".join("%s %.1f s" % (k, v.seconds) for k, v in runs_done)))
    if failures:
        return 1
    # Skipped figures (a missing ../shared/datasets recording) make ctest say Skipped, not
    # Passed (SKIP_RETURN_CODE 77, as every test program of the suite); CI allows none.
    return 77 if skipped else 0


if __name__ == "__main__":
    sys.exit(main())
