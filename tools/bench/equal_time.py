#!/usr/bin/python3
"""Equal-time benchmark: the thesis's Table 5.1 (Popov et al. 2015 as re-implemented in the
thesis of ../shared/seed, chapter 5) re-measured with lightpath, with error-versus-time curves.

For each scene and each integrator (bdpt, pcbpt, and path for reference) it renders for the same
wall-clock budget (--time-limit; scene loading is not counted), once with all paths and once with
inner paths only (--inner: s >= 2 and t >= 2; path has none), with two independent seeds, the
integrators in turn so that the machine's speed drifts hit all alike. Each render also keeps its
image at intermediate times (--checkpoints), which give the error-versus-time curves.

Error: normalised RMSE, sqrt(mean over pixels and channels of (I - R)^2) / mean(R), measured two
ways (docs/benchmark.md):
  - against the shared reference where one exists, less the reference's own noise estimated from
    its two halves A, B: var_ref = mean((A - B)^2) / 4;
  - from the two independent renders a, b alone: MSE = mean((a - b)^2) / 2 (an unbiased
    integrator's MSE is its variance; the bias tests show ours are unbiased). This is the only
    estimate for inner-path images, which no independent renderer makes.
and, as a second column, pbrt-v4's relative MSE, mean((I - R)^2 / (R^2 + 0.01)).

  tools/bench/equal_time.py [--time 45] [--scenes veach-ajar,living-room-2-slit,...] [--quick]
                            [--out docs/results] [--build build] [--shared ../shared] [--threads N]

Writes to --out: table.md (Table 5.1 laid out as the thesis's, beside its numbers), errors.csv
(every checkpoint), <scene>-error-vs-time.png and <scene>-sheet.png. --quick: short budgets and
two scenes, at most about 5 minutes on 2 cores (what CI runs).
"""
import argparse
import csv
import datetime
import math
import os
import platform
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

# name: (bench file under scenes/, reference key in refs.tsv / refs-path.tsv or None)
SCENES = {
    "veach-ajar": ("veach-ajar/bench.xml", "veach-ajar"),
    "living-room-2-slit": ("living-room-2/bench-slit.xml", None),
    "dining-room": ("dining-room/bench.xml", "dining-room"),
    "dining-room-arealight": ("dining-room/bench-arealight.xml", "dining-room-arealight"),
    "living-room-2": ("living-room-2/bench.xml", "living-room-2"),
    "cornell-box": ("cornell-box/bench.xml", "cornell-box"),
}
DEFAULT_SCENES = list(SCENES)
QUICK_SCENES = ["veach-ajar", "cornell-box"]

# The thesis's Table 5.1: (BDPT, PCBPT, E_B/E_P) for all paths, then for inner paths.
THESIS = {
    "veach-ajar": ("Veach Ajar Door", (0.073, 0.061, 1.20), (0.088, 0.040, 2.20)),
    "living-room-2-slit": ("The White Room", (0.130, 0.022, 5.90), (0.147, 0.013, 11.31)),
    "dining-room": ("The Dining Room", (0.022, 0.035, 0.63), (0.021, 0.011, 1.91)),
}
# The goals of the issue that asked for this benchmark: 1.5 times the thesis's E_B/E_P on Veach
# Ajar and the White Room slit, at least 1.0 on the Dining Room with all paths (None: no goal).
GOALS = {"veach-ajar": (1.80, 3.30), "living-room-2-slit": (8.85, 16.97), "dining-room": (1.0, None)}
INTEGRATORS = {"all": ["bdpt", "pcbpt", "path"], "inner": ["bdpt", "pcbpt"]}
# --sweep: pcbpt with one setting changed at a time from the thesis's (M = 100, K = 10) and our
# uniform share 0.25, beside bdpt and the default pcbpt, all rendered in the same run.
SWEEP = [("pcbpt-M30", ["emitterPaths=30"]), ("pcbpt-M300", ["emitterPaths=300"]),
         ("pcbpt-K3", ["connections=3"]), ("pcbpt-K30", ["connections=30"]),
         ("pcbpt-u0.1", ["uniformShare=0.1"]), ("pcbpt-u0.5", ["uniformShare=0.5"]),
         ("pcbpt-recordBsdf", ["recordBsdf=true"]), ("pcbpt-distance", ["interpolation=distance"]),
         ("pcbpt-normal", ["interpolation=normal"]),
         ("pcbpt-c4", ["misCounts=4"]), ("pcbpt-c16", ["misCounts=16"]), ("pcbpt-c64", ["misCounts=64"]),
         ("pcbpt-uncorrelated", ["misCounts=uncorrelated"]), ("pcbpt-auto", ["autoSelect=true"]),
         ("pcbpt-thesis", ["recordLookup=kdtree", "autoSelect=false"]),
         ("pcbpt-c64-K3", ["misCounts=64", "connections=3"]), ("pcbpt-c64-K5", ["misCounts=64", "connections=5"]),
         ("pcbpt-c64-M30", ["misCounts=64", "emitterPaths=30"]),
         ("pcbpt-c64-M50-K5", ["misCounts=64", "emitterPaths=50", "connections=5"]),
         ("pcbpt-c64-u0.1", ["misCounts=64", "uniformShare=0.1"]),
         ("pcbpt-c64-C0.02", ["misCounts=64", "cacheRatio=0.02"]),
         ("pcbpt-c64-C0.01", ["misCounts=64", "cacheRatio=0.01"]),
         ("pcbpt-c64-knn3", ["misCounts=64", "knn=3"]),
         ("pcbpt-c64-C0.005", ["misCounts=64", "cacheRatio=0.005"]),
         ("pcbpt-c64-C0.0025", ["misCounts=64", "cacheRatio=0.0025"]),
         ("pcbpt-c64-C0.01-knn3", ["misCounts=64", "cacheRatio=0.01", "knn=3"]),
         ("pcbpt-c64-C0.01-M200", ["misCounts=64", "cacheRatio=0.01", "emitterPaths=200"]),
         # cache-guided next-event estimation (cacheDirect), alone and with count 64 at ratio 0.01; these
         # and the thesis's setting with the kd-tree queries they were measured with (docs/pcbpt.md)
         ("pcbpt-direct", ["recordLookup=kdtree", "autoSelect=false", "cacheDirect=true"]),
         ("pcbpt-direct-d16", ["recordLookup=kdtree", "autoSelect=false", "cacheDirect=true", "directCount=16"]),
         ("pcbpt-c64-C0.01-fixed", ["recordLookup=kdtree", "autoSelect=false", "misCounts=64", "cacheRatio=0.01"]),
         ("pcbpt-c64-C0.01-direct", ["recordLookup=kdtree", "autoSelect=false", "misCounts=64", "cacheRatio=0.01", "cacheDirect=true"]),
         ("pcbpt-c64-C0.01-direct-d16",
          ["recordLookup=kdtree", "autoSelect=false", "misCounts=64", "cacheRatio=0.01", "cacheDirect=true", "directCount=16"]),
         ("pcbpt-auto-direct", ["recordLookup=kdtree", "autoSelect=true", "cacheDirect=true"]),
         # the cache for next-event estimation only (cacheInner=false: the inner paths are bdpt's)
         ("pcbpt-nee-K1", ["recordLookup=kdtree", "autoSelect=false", "cacheDirect=true", "cacheInner=false", "plainDirect=false", "connections=1"]),
         ("pcbpt-nee-K2", ["recordLookup=kdtree", "autoSelect=false", "cacheDirect=true", "cacheInner=false", "plainDirect=false", "connections=2"]),
         ("pcbpt-nee-K1-beside", ["recordLookup=kdtree", "autoSelect=false", "cacheDirect=true", "cacheInner=false", "directCount=16",
                                  "connections=1"]),
         ("pcbpt-nee-K1-C0.01", ["recordLookup=kdtree", "autoSelect=false", "cacheDirect=true", "cacheInner=false", "plainDirect=false",
                                 "connections=1", "cacheRatio=0.01"]),
         ("pcbpt-nee-K1-C0.0025", ["recordLookup=kdtree", "autoSelect=false", "cacheDirect=true", "cacheInner=false", "plainDirect=false",
                                   "connections=1", "cacheRatio=0.0025"]),
         # the lookup grid for the records (recordLookup=grid)
         ("pcbpt-nee-K1-C0.0025-grid", ["autoSelect=false", "cacheDirect=true", "cacheInner=false",
                                        "plainDirect=false", "connections=1", "cacheRatio=0.0025", "recordLookup=grid"]),
         ("pcbpt-c64-C0.01-grid", ["autoSelect=false", "misCounts=64", "cacheRatio=0.01", "recordLookup=grid"]),
         ("pcbpt-grid", ["recordLookup=grid"]),
         ("pcbpt-nee-K1-M300", ["recordLookup=kdtree", "autoSelect=false", "cacheDirect=true", "cacheInner=false", "plainDirect=false",
                                "connections=1", "emitterPaths=300"])]
SWEEP_SCENES = ["veach-ajar", "living-room-2-slit", "dining-room"]
# label -> (integrator, its -P parameters)
CONFIGS = {"bdpt": ("bdpt", []), "pcbpt": ("pcbpt", []), "path": ("path", [])}
CONFIGS.update({label: ("pcbpt", params) for label, params in SWEEP})


def fail(message):
    sys.exit("equal_time: " + message)


def read_references(shared):
    """key -> (reference, half A, half B) paths; refs-path.tsv supersedes refs.tsv (its README:
    Mitsuba's bdpt is wrong on the scenes it lists)."""
    refs = {}
    for table in ("refs.tsv", "refs-path.tsv"):
        path = os.path.join(shared, "references", table)
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                key, ref = line.rstrip("\n").split("\t")[:2]
                stem = os.path.join(shared, "references", ref[:-len(".exr")])
                refs[key] = (stem + ".exr", stem + "-halfA.exr", stem + "-halfB.exr")
    return refs


class Images:
    """Reads EXRs through the project's exr2npy (numpy has no EXR reader)."""

    def __init__(self, build, scratch):
        self.tool = os.path.join(build, "exr2npy")
        if not os.access(self.tool, os.X_OK):
            fail("no exr2npy at %s (build the project first, or use --build)" % self.tool)
        self.scratch = scratch

    def read(self, path):
        npy = os.path.join(self.scratch, "read.npy")
        run = subprocess.run([self.tool, path, npy], capture_output=True, text=True)
        if run.returncode != 0:
            fail("cannot read %s: %s" % (path, run.stderr.strip()))
        attributes = dict(line.split("\t", 1) for line in run.stdout.splitlines() if "\t" in line)
        image = np.load(npy).astype(np.float64)[:, :, :3]
        return image, attributes


def noise_free_mse(image, ref, var_ref):
    return float(np.mean((image - ref) ** 2) - var_ref)


def nrmse(mse, mean):
    """NaN when the noise-corrected MSE is not positive: the error is below what the
    reference's own noise lets us measure."""
    return math.sqrt(mse) / mean if mse > 0 else float("nan")


def ratio(a, b):
    return a / b if b > 0 and not math.isnan(a) else float("nan")


def block_means(x, size=16):
    h, w = x.shape[0] // size * size, x.shape[1] // size * size
    return x[:h, :w].reshape(h // size, size, w // size, size).mean(axis=(1, 3)).ravel()


def tonemap(image, exposure):
    """sRGB preview of a linear image scaled by `exposure` (the same for every image of a sheet)."""
    v = np.clip(image * exposure, 0.0, 1.0)
    return np.where(v <= 0.0031308, 12.92 * v, 1.055 * np.power(v, 1 / 2.4) - 0.055)


def machine():
    model = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return "%s, %d cores, %s" % (model, os.cpu_count() or 0, platform.platform())


def commit():
    try:
        run = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return run.stdout.strip() + (" (with uncommitted changes)" if dirty else "") if run.returncode == 0 else "unknown"
    except OSError:
        return "unknown"


def render(exe, scene_file, label, mode, seed, budget, checkpoints, threads, out):
    integrator, params = CONFIGS[label]
    cmd = [exe, "-i", integrator, "--seed", str(seed), "--time-limit", str(budget), "-z", "-q", "-o", out]
    for p in params:
        cmd += ["-P", p]
    if checkpoints:
        cmd += ["--checkpoints", ",".join("%g" % c for c in checkpoints)]
    if mode == "inner":
        cmd.append("--inner")
    if threads:
        cmd += ["-p", str(threads)]
    cmd.append(scene_file)
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        fail("%s failed (exit %d):\n%s" % (" ".join(cmd), run.returncode, run.stderr[-2000:]))


def checkpoint_file(out, t):
    return out[:-len(".exr")] + "-t%g.exr" % t


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--time", type=float, default=None, help="seconds per render (default 45; 3 with --quick)")
    ap.add_argument("--renders", default="", help="keep the renders in this folder (default: a temporary one)")
    ap.add_argument("--reuse", action="store_true", help="with --renders: use the renders already there, render only what is missing")
    ap.add_argument("--scenes", default="", help="comma-separated, from: " + ", ".join(SCENES))
    ap.add_argument("--seeds", type=int, default=2, help="independent renders per integrator and mode (at least 2)")
    ap.add_argument("--quick", action="store_true", help="short budgets and two scenes (CI)")
    ap.add_argument("--sweep", action="store_true",
                    help="pcbpt settings one at a time (M, K, uniform share, recordBsdf, interpolation) beside bdpt and the defaults; writes sweep.md")
    ap.add_argument("--settings", default="",
                    help="with --sweep: only these of its settings (comma-separated labels, e.g. pcbpt-K3,pcbpt-normal)")
    ap.add_argument("--sweep-file", default="sweep.md", help="with --sweep: the Markdown file written into --out")
    ap.add_argument("--sweep-all-only", action="store_true",
                    help="with --sweep: render the settings with all paths only (bdpt and pcbpt in both modes)")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "results"), help="output folder")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"), help="build folder with lightpath and exr2npy")
    ap.add_argument("--shared", default=os.path.join(ROOT, "..", "shared"), help="the shared folder")
    ap.add_argument("--threads", type=int, default=0, help="render threads (default: all cores)")
    args = ap.parse_args()
    measured = commit()  # before anything is written into --out (which may be in the repository)
    started = datetime.datetime.now()
    try:
        import matplotlib  # noqa: F401 -- needed for the plots; fail before hours of rendering
    except ImportError:
        fail("needs python3-matplotlib (tools/install-deps.sh installs it)")

    budget = args.time if args.time is not None else (3.0 if args.quick else 45.0)
    scenes = args.scenes.split(",") if args.scenes else (
        QUICK_SCENES if args.quick else SWEEP_SCENES if args.sweep else DEFAULT_SCENES)
    global INTEGRATORS
    if args.sweep:
        chosen = args.settings.split(",") if args.settings else [label for label, _ in SWEEP]
        unknown = [c for c in chosen if c not in dict(SWEEP)]
        if unknown:
            fail("unknown setting %s (have: %s)" % (", ".join(unknown), ", ".join(label for label, _ in SWEEP)))
        labels = ["bdpt", "pcbpt"] + chosen
        # --sweep-all-only: the settings with all paths only (inner-path images of other MIS
        # counts are other integrals, which the inner columns could not compare with bdpt's).
        INTEGRATORS = {"all": labels, "inner": ["bdpt", "pcbpt"] if args.sweep_all_only else labels}
    unknown = [s for s in scenes if s not in SCENES]
    if unknown:
        fail("unknown scene %s (have: %s)" % (", ".join(unknown), ", ".join(SCENES)))
    if args.seeds < 2:
        fail("--seeds must be at least 2 (the two-render error estimate needs a pair)")
    if not budget > 0:
        fail("--time must be positive")
    exe = os.path.join(args.build, "lightpath")
    if not os.access(exe, os.X_OK):
        fail("no lightpath executable at %s (use --build)" % exe)
    refs = read_references(args.shared)
    checkpoints = [t for t in (5, 10, 20, 40, 80) if t < budget] if budget > 10 else [budget / 8, budget / 4, budget / 2]
    times = checkpoints + [budget]
    os.makedirs(args.out, exist_ok=True)

    rows = []  # the CSV
    table = {}  # (scene, mode, integrator) -> (nRMSE, relMSE, seconds, spp) at the full budget
    checks = []  # the agreement of the two estimates
    with tempfile.TemporaryDirectory() as scratch:
        images = Images(args.build, scratch)
        render_dir = args.renders or scratch
        os.makedirs(render_dir, exist_ok=True)
        stats = {}  # scene -> the statistics of pcbpt's first all-path render (time split)
        settings = {}  # (scene, integrator) -> (its EXR header's integrator string, width, height)
        for scene in scenes:
            bench, key = SCENES[scene]
            scene_file = os.path.join(args.shared, "scenes", bench)
            if not os.path.isfile(scene_file):
                fail("no scene file %s" % scene_file)
            # Render: seeds outermost, integrators innermost, so that the integrators alternate.
            files = {}
            for seed in range(1, args.seeds + 1):
                for mode in ("all", "inner"):
                    for integrator in INTEGRATORS[mode]:
                        out = os.path.join(render_dir, "%s-%s-%s-%d.exr" % (scene, mode, integrator, seed))
                        done = args.reuse and os.path.isfile(out) and all(
                            os.path.isfile(checkpoint_file(out, t)) for t in checkpoints)
                        if not done:
                            print("equal_time: %s %s %s seed %d, %g s" % (scene, mode, integrator, seed, budget), flush=True)
                            render(exe, scene_file, integrator, mode, seed, budget, checkpoints, args.threads, out)
                        files[(mode, integrator, seed)] = out
            reference = None
            if key in refs and not all(os.path.isfile(p) for p in refs[key]):
                print("equal_time: warning: %s's reference or one of its halves is missing (%s); its all-path errors "
                      "come from the render pairs alone" % (scene, ", ".join(p for p in refs[key] if not os.path.isfile(p))),
                      flush=True)
            if key in refs and all(os.path.isfile(p) for p in refs[key]):
                ref, a, b = (images.read(p)[0] for p in refs[key])
                reference = (ref, float(np.mean((a - b) ** 2)) / 4.0, (a - b) ** 2 / 4.0)
            sheet = {}
            for mode in ("all", "inner"):
                finals = {}
                for integrator in INTEGRATORS[mode]:
                    for seed in range(1, args.seeds + 1):
                        finals[(integrator, seed)], attr = images.read(files[(mode, integrator, seed)])
                        if mode == "all" and integrator == "pcbpt" and seed == 1:
                            stats[scene] = attr
                        if mode == "all" and seed == 1:
                            shape = finals[(integrator, seed)].shape
                            settings[(scene, integrator)] = (attr.get("lightpath.integrator", "?"), shape[1], shape[0])
                # One normaliser per scene and mode, shared by the integrators: the reference's
                # mean, else the mean of the mode's final bdpt and pcbpt renders (path's fireflies
                # would move it).
                pooled = np.mean([img for (name, _), img in finals.items() if name != "path"], axis=0)
                use_ref = reference is not None and mode == "all"
                target = reference[0] if use_ref else pooled
                mean = float(np.mean(target))
                for integrator in INTEGRATORS[mode]:
                    for t in times:
                        imgs, secs, spps = [], [], []
                        for seed in range(1, args.seeds + 1):
                            f = files[(mode, integrator, seed)]
                            img, attr = images.read(f if t == budget else checkpoint_file(f, t))
                            imgs.append(img)
                            secs.append(float(attr.get("lightpath.renderTime", "nan")))
                            spps.append(int(attr.get("lightpath.spp", "0")))
                        # Pair estimate from seeds 1 and 2 (and more pairs if there are seeds).
                        pair = [float(np.mean((imgs[i] - imgs[i + 1]) ** 2)) / 2 for i in range(0, len(imgs) - 1, 2)]
                        mse_pair = float(np.mean(pair))
                        rel_pair = float(np.mean([np.mean((imgs[i] - imgs[i + 1]) ** 2 / 2 / (target ** 2 + 0.01))
                                                  for i in range(0, len(imgs) - 1, 2)]))
                        mse_ref = rel_ref = float("nan")
                        if use_ref:
                            ref, var_ref, var_map = reference
                            mse_ref = float(np.mean([noise_free_mse(img, ref, var_ref) for img in imgs]))
                            rel_ref = float(np.mean([np.mean((img - ref) ** 2 / (ref ** 2 + 0.01)) for img in imgs]) -
                                            np.mean(var_map / (ref ** 2 + 0.01)))
                        row = {"scene": scene, "mode": mode, "integrator": integrator, "budget_s": t,
                               "seconds": float(np.mean(secs)), "spp": float(np.mean(spps)),
                               "nrmse_ref": nrmse(mse_ref, mean) if use_ref else float("nan"),
                               "nrmse_pair": nrmse(mse_pair, mean), "relmse_ref": rel_ref, "relmse_pair": rel_pair}
                        rows.append(row)
                        if t == budget:
                            # Whole passes overrun the budget (pcbpt's longer passes by more): the
                            # table compares errors scaled to exactly the budget, as an unbiased
                            # render's would be (MSE proportional to 1 / time).
                            over = row["seconds"] / budget if row["seconds"] > 0 else float("nan")
                            best = (row["nrmse_ref"] if use_ref else row["nrmse_pair"]) * math.sqrt(over)
                            table[(scene, mode, integrator)] = (best, (rel_ref if use_ref else rel_pair) * over,
                                                                row["seconds"], row["spp"])
                            sheet[(mode, integrator)] = (imgs[0], best)
                            if use_ref:
                                # Do the two estimates agree? Per 16x16 block, the reference estimate
                                # less the pair estimate; its mean must be within 3 standard errors of 0.
                                ref, var_ref, var_map = reference
                                per_ref = np.mean([np.mean((img - ref) ** 2 - var_map, axis=2) for img in imgs], axis=0)
                                per_pair = np.mean([np.mean((imgs[i] - imgs[i + 1]) ** 2, axis=2) / 2
                                                    for i in range(0, len(imgs) - 1, 2)], axis=0)
                                d = block_means(per_ref - per_pair)
                                se = float(np.std(d, ddof=1) / math.sqrt(len(d)))
                                ok = abs(float(np.mean(d))) <= 3 * se
                                checks.append((scene, integrator, nrmse(mse_ref, mean), nrmse(mse_pair, mean), ok))
                if mode == "all":
                    sheet[("all", "reference")] = (target if use_ref else pooled, None)
                else:
                    sheet[("inner", "reference")] = (pooled, None)
            if not args.sweep:
                write_sheet(args.out, scene, sheet, budget, reference is not None)
        if not args.sweep:
            write_csv(args.out, rows, "errors.csv")
            write_plots(args.out, scenes, rows)
        else:
            write_csv(args.out, rows, os.path.splitext(args.sweep_file)[0] + "-errors.csv")
    wall = (datetime.datetime.now() - started).total_seconds()
    if args.sweep:
        write_sweep(args.out, scenes, table, budget, args, measured, wall)
        print(open(os.path.join(args.out, args.sweep_file)).read())
        return
    write_table(args.out, scenes, table, checks, budget, checkpoints, args, measured, stats, settings, wall)
    print(open(os.path.join(args.out, "table.md")).read())
    if not all(ok for *_, ok in checks):
        print("equal_time: the two error estimates DISAGREE for some all-path renders (see table.md)")


def write_csv(out, rows, name):
    with open(os.path.join(out, name), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})


def write_plots(out, scenes, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for scene in scenes:
        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        for ax, mode in zip(axes, ("all", "inner")):
            for integrator in INTEGRATORS[mode]:
                pts = [r for r in rows if r["scene"] == scene and r["mode"] == mode and r["integrator"] == integrator]
                x = [r["seconds"] for r in pts]
                y = [r["nrmse_ref"] if not math.isnan(r["nrmse_ref"]) else r["nrmse_pair"] for r in pts]
                ax.loglog(x, y, "o-", label=integrator)
            ax.set_title("%s, %s paths" % (scene, mode))
            ax.set_xlabel("render time [s]")
            ax.set_ylabel("nRMSE")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, "%s-error-vs-time.png" % scene), dpi=90)
        plt.close(fig)


def write_sheet(out, scene, sheet, budget, has_reference):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    columns = ["reference", "bdpt", "pcbpt"]
    fig, axes = plt.subplots(2, 3, figsize=(12, 5.2))
    # One exposure for the whole sheet (from the all-path reference), so that the inner-path row
    # shows how much of the image the inner paths are.
    exposure = 0.18 / max(float(np.mean(sheet[("all", "reference")][0])), 1e-12)
    for r, mode in enumerate(("all", "inner")):
        for c, name in enumerate(columns):
            ax = axes[r][c]
            ax.axis("off")
            img, err = sheet[(mode, name)]
            ax.imshow(tonemap(img, exposure))
            if name == "reference":
                label = ("reference" if (mode == "all" and has_reference) else "mean of all renders") + ", " + mode
            else:
                label = "%s, %s, %g s (seed 1): nRMSE %.4f (2 seeds)" % (name, mode, budget, err)
            ax.set_title(label, fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "%s-sheet.png" % scene), dpi=90)
    plt.close(fig)


def write_sweep(out, scenes, table, budget, args, measured, wall):
    lines = ["# pcbpt settings at equal time (one changed at a time)", "",
             "- date: %s" % datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
             "- machine: %s" % machine(), "- commit: %s" % measured,
             "- the whole run took %.1f min" % (wall / 60) if not args.reuse else
             "- analysis of renders kept by an earlier run (--reuse; the EXRs do not record the commit that made them)",
             "- budget: %g s per render, %d seeds per setting and mode, threads: %s; errors as in table.md" % (
                 budget, args.seeds, args.threads or "all"), "",
             "E_B/E: bdpt's nRMSE over the setting's (above 1: better than bdpt); spp: passes reached (two seeds' "
             "mean); pass cost: bdpt's spp over the setting's.", "",
             "| scene | setting | nRMSE all | E_B/E all | E_B/E by relMSE, all | nRMSE inner | E_B/E inner | spp | pass cost in bdpt passes |",
             "|---|---|---|---|---|---|---|---|---|"]
    for scene in scenes:
        b, bi = table[(scene, "all", "bdpt")], table[(scene, "inner", "bdpt")]
        for label in INTEGRATORS["all"]:
            a, i = table[(scene, "all", label)], table.get((scene, "inner", label))
            name = label if label != "pcbpt" else "pcbpt (its defaults)"
            inner = "%.4f | %.2f" % (i[0], ratio(bi[0], i[0])) if i else "- | -"
            lines.append("| %s | %s | %.4f | %.2f | %.2f | %s | %d | %.2f |" % (
                scene, name, a[0], ratio(b[0], a[0]), ratio(math.sqrt(max(b[1], 0.0)), math.sqrt(max(a[1], 0.0))),
                inner, a[3], ratio(b[3], a[3])))
    with open(os.path.join(out, args.sweep_file), "w") as f:
        f.write("\n".join(lines) + "\n")


def write_table(out, scenes, table, checks, budget, checkpoints, args, measured, stats, settings, wall):
    lines = ["# Equal-time benchmark (Table 5.1 re-measured)", "",
             "- date: %s" % datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
             "- machine: %s" % machine(),
             "- commit: %s" % measured,
             "- the whole run took %.1f min (renders, scene loads and this analysis)" % (wall / 60) if not args.reuse else
             "- analysis of renders kept by an earlier run (--reuse; the EXRs do not record the commit that made them), "
             "%.1f min" % (wall / 60),
             "- budget: %g s per render (scene loading not counted), checkpoints %s s, %d seeds per integrator and mode, "
             "threads: %s" % (budget, ", ".join("%g" % c for c in checkpoints), args.seeds, args.threads or "all"),
             "- settings: the bench files' (resolution, maxDepth), as each integrator's EXR header says (table below); "
             "pcbpt at its defaults: the thesis's cache (M = 100, K = 10, C = 0.04 W H, 6 neighbours) plus the "
             "uniform share 0.25 that an unbiased result needs (the thesis had none), and autoSelect, which chooses "
             "per scene the MIS count, the cache ratio or no cache (below; docs/pcbpt.md), and the records' "
             "lookup grid; `-P autoSelect=false -P recordLookup=kdtree` is the thesis's pcbpt",
             "- error: nRMSE against the reference less its own noise where one exists (all paths), else from the two "
             "renders (inner paths; the White Room slit); docs/benchmark.md. Scaled to exactly the budget "
             "(x sqrt(seconds / budget)), since whole passes overrun it by different amounts", "",
             "| scene | BDPT | PCBPT | E_B/E_P | BDPT inner | PCBPT inner | E_B/E_P inner | thesis E_B/E_P | thesis inner "
             "| E_B/E_P by relMSE, all / inner | path | spp bdpt / pcbpt / path | spp inner bdpt / pcbpt |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    avg = {k: [] for k in ("b", "p", "r", "bi", "pi", "ri")}
    for scene in scenes:
        b, p = table[(scene, "all", "bdpt")], table[(scene, "all", "pcbpt")]
        bi, pi = table[(scene, "inner", "bdpt")], table[(scene, "inner", "pcbpt")]
        pa = table[(scene, "all", "path")]
        thesis = THESIS.get(scene)
        if thesis:
            for k, v in (("b", b[0]), ("p", p[0]), ("r", ratio(b[0], p[0])), ("bi", bi[0]), ("pi", pi[0]),
                         ("ri", ratio(bi[0], pi[0]))):
                avg[k].append(v)
        rel = [math.sqrt(ratio(x[1], y[1])) if ratio(x[1], y[1]) >= 0 else float("nan") for x, y in ((b, p), (bi, pi))]
        lines.append("| %s | %.4f | %.4f | %.2f | %.4f | %.4f | %.2f | %s | %s | %.2f / %.2f | %.4f | %d / %d / %d | %d / %d |" % (
            scene, b[0], p[0], ratio(b[0], p[0]), bi[0], pi[0], ratio(bi[0], pi[0]),
            "%.2f" % thesis[1][2] if thesis else "-", "%.2f" % thesis[2][2] if thesis else "-", rel[0], rel[1], pa[0],
            b[3], p[3], pa[3], bi[3], pi[3]))
    if avg["r"]:
        mean = {k: sum(v) / len(v) for k, v in avg.items()}
        full = len(avg["r"]) == 3
        lines.append("| average of the thesis's scenes | %.4f | %.4f | %.2f | %.4f | %.4f | %.2f | %s | %s | | | | |" % (
            mean["b"], mean["p"], mean["r"], mean["bi"], mean["pi"], mean["ri"],
            "2.60" if full else "-", "5.14" if full else "-"))
    lines += ["", "E_B/E_P: BDPT's nRMSE over PCBPT's at equal time (above 1: PCBPT better). The spp columns are the "
              "passes each integrator reached in the budget (two seeds' mean); bdpt's over pcbpt's is what a pcbpt pass "
              "costs in bdpt passes (its overhead, all that matters on the Cornell box). E_B/E_P by relMSE: the square root "
              "of bdpt's relMSE over pcbpt's (comparable with the nRMSE ratio)."]
    goals = [s for s in scenes if s in GOALS]
    if goals:
        lines += ["", "Against the goals (1.5 times the thesis's E_B/E_P on Veach Ajar and the White Room slit, at least "
                  "1.0 on the Dining Room with all paths); ours / goal below 1: short by that factor:", "",
                  "| scene | goal all | ours all | ours / goal | goal inner | ours inner | ours / goal |",
                  "|---|---|---|---|---|---|---|"]
        for scene in goals:
            ga, gi = GOALS[scene]
            ra = ratio(table[(scene, "all", "bdpt")][0], table[(scene, "all", "pcbpt")][0])
            ri = ratio(table[(scene, "inner", "bdpt")][0], table[(scene, "inner", "pcbpt")][0])
            lines.append("| %s | %.2f | %.2f | %.2f | %s | %.2f | %s |" % (
                scene, ga, ra, ra / ga, "%.2f" % gi if gi else "-", ri, "%.2f" % (ri / gi) if gi else "-"))
    if settings:
        lines += ["", "Resolution and settings per scene (each integrator's EXR header, its first all-path render):", "",
                  "| scene | resolution | integrator |", "|---|---|---|"]
        for (scene, integrator), (text, w, h) in settings.items():
            lines.append("| %s | %d x %d | %s |" % (scene, w, h, text))
    if stats:
        lines += ["", "pcbpt's time split per pass (its first all-path render; seconds, all threads) and cache:", "",
                  "| scene | passes | emitter paths | cache paths | CDF build | pixels | records | pool | cache MB |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for scene in scenes:
            a = stats.get(scene)
            if not a:
                continue
            n = max(1, int(a.get("lightpath.spp", "1")))
            per = ["%.3f" % (float(a.get("lightpath.stats." + k, "nan")) / n)
                   for k in ("secondsEmitterPaths", "secondsCachePaths", "secondsCdfBuild", "secondsPixels")]
            lines.append("| %s | %d | %s | %s | %s | %.1f |" % (
                scene, n, " | ".join(per), a.get("lightpath.stats.cacheRecordsPerPass", "?"),
                a.get("lightpath.stats.poolVerticesPerPass", "?"), float(a.get("lightpath.stats.cacheMemoryMB", "nan"))))
    chosen = [(scene, stats[scene].get("lightpath.stats.autoChoice")) for scene in scenes if stats.get(scene)]
    if any(choice for _, choice in chosen):
        lines += ["", "What pcbpt's autoSelect chose (its first all-path render's EXR header; docs/pcbpt.md):", "",
                  "| scene | choice | pilot seconds |", "|---|---|---|"]
        for scene, choice in chosen:
            lines.append("| %s | %s | %s |" % (scene, choice or "-",
                                                stats[scene].get("lightpath.stats.secondsPilot", "-")))
    lines += ["", "The thesis's Table 5.1 (nRMSE; its own equal-time renders in Mitsuba 0.6):", "",
              "| scene | BDPT | PCBPT | E_B/E_P | BDPT inner | PCBPT inner | E_B/E_P inner |", "|---|---|---|---|---|---|---|"]
    for scene, (name, a, i) in THESIS.items():
        lines.append("| %s (%s) | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f |" % (name, scene, *a, *i))
    lines.append("| Average | 0.075 | 0.040 | 2.60 | 0.085 | 0.021 | 5.14 |")
    lines += ["", "relMSE (pbrt-v4's, mean((I - R)^2 / (R^2 + 0.01))), at the budget:", "",
              "| scene | bdpt | pcbpt | path | bdpt inner | pcbpt inner |", "|---|---|---|---|---|---|"]
    for scene in scenes:
        lines.append("| %s | %.3g | %.3g | %.3g | %.3g | %.3g |" % (scene, table[(scene, "all", "bdpt")][1],
                     table[(scene, "all", "pcbpt")][1], table[(scene, "all", "path")][1],
                     table[(scene, "inner", "bdpt")][1], table[(scene, "inner", "pcbpt")][1]))
    if checks:
        lines += ["", "The two error estimates of the all-path renders (against the reference, and from the two renders "
                  "alone), nRMSE; 'agree' when their difference is within three standard errors (over 16x16 blocks):", "",
                  "| scene | integrator | against the reference | from the pair | |", "|---|---|---|---|---|"]
        for scene, integrator, r, p, ok in checks:
            lines.append("| %s | %s | %.4f | %.4f | %s |" % (scene, integrator, r, p, "agree" if ok else "DISAGREE"))
    lines += ["", "Error-versus-time curves: <scene>-error-vs-time.png and errors.csv; images: <scene>-sheet.png."]
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
