#!/usr/bin/python3
"""Where the error of bdpt and pcbpt comes from: the variance of one pass split into the inner
paths (s >= 2 and t >= 2, which pcbpt's cache connects) and the boundary strategies (emitter hits,
next-event estimation, light tracing, which pcbpt makes exactly as bdpt does), and into the
strategies (s, t) that carry most of it; from these and the pass times, the equal-time ratio
E_B/E_P that the equal-time benchmark should measure.

  tools/bench/error_split.py [--scenes veach-ajar,living-room-2-slit,dining-room]
                             [--spp-bdpt 64] [--spp-pcbpt 16] [--out docs/results]

Each integrator renders each scene twice (seeds 1 and 2) with `--strategies`, which writes the
part images (bdpt: part-inner and part-boundary; pcbpt: part-cache and part-bdpt, the same split)
and the weighted image of every strategy up to strategyMaxDepth (5). For any of these images X,
the variance of one pass is spp * mean((X_1 - X_2)^2) / 2 (two independent renders of an unbiased
integrator), reported relative to the squared mean of the whole image. At equal time T an
integrator renders T / (seconds per pass) passes, so

  E_B / E_P = sqrt( (V_bdpt * seconds_bdpt) / (V_pcbpt * seconds_pcbpt) )

with V the variance of one pass of the image (all paths) or of its inner part (inner paths).
Writes error-split.md and error-split.csv into --out. --quick: the Cornell box at 64 x 36 pixels, a few passes (CI).
"""
import argparse
import csv
import datetime
import glob
import math
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import equal_time as et  # noqa: E402 -- the scene list, the EXR reader, the machine and commit lines

THESIS_SCENES = ["veach-ajar", "living-room-2-slit", "dining-room"]
# integrator -> (its inner part, its boundary part)
PARTS = {"bdpt": ("part-inner", "part-boundary"), "pcbpt": ("part-cache", "part-bdpt")}
STRATEGY = re.compile(r"-s(\d+)-t(\d+)-weighted\.exr$")


def render(exe, scene_file, integrator, spp, seed, threads, defines, out, params=()):
    cmd = [exe, "-i", integrator, "--spp", str(spp), "--seed", str(seed), "--strategies", "-z", "-q", "-o", out]
    for d in defines:
        cmd += ["-D", d]
    for p in params:
        cmd += ["-P", p]
    if threads:
        cmd += ["-p", str(threads)]
    cmd.append(scene_file)
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        et.fail("%s failed (exit %d):\n%s" % (" ".join(cmd), run.returncode, run.stderr[-2000:]))


def pass_variance(images, a, b, spp):
    """Variance of one pass of the image pair (a, b): spp * mean((a - b)^2) / 2."""
    return spp * float(np.mean((images.read(a)[0] - images.read(b)[0]) ** 2)) / 2.0


def split(images, stem1, stem2, integrator, spp):
    """The per-pass variances and means of one integrator's two renders."""
    img1, attr1 = images.read(stem1 + ".exr")
    img2, attr2 = images.read(stem2 + ".exr")
    mean = float(np.mean(img1 + img2)) / 2.0
    seconds = np.mean([float(a.get("lightpath.renderTime", "nan")) / float(a.get("lightpath.spp", "nan"))
                       for a in (attr1, attr2)])
    inner, boundary = PARTS[integrator]
    result = {"mean": mean, "seconds": float(seconds),
              "all": spp * float(np.mean((img1 - img2) ** 2)) / 2.0,
              # The same with every value clamped at 1, as an error measured on a display image
              # sees it (the brightest pixels' noise, e.g. an emitter seen directly, is cut off).
              "clamped": spp * float(np.mean((np.minimum(img1, 1.0) - np.minimum(img2, 1.0)) ** 2)) / 2.0,
              "inner": pass_variance(images, "%s-%s.exr" % (stem1, inner), "%s-%s.exr" % (stem2, inner), spp),
              "boundary": pass_variance(images, "%s-%s.exr" % (stem1, boundary), "%s-%s.exr" % (stem2, boundary), spp),
              "inner_mean": float(np.mean(images.read("%s-%s.exr" % (stem1, inner))[0])),
              "strategies": []}
    for f in sorted(glob.glob(stem1 + "-s*-t*-weighted.exr")):
        m = STRATEGY.search(f)
        other = stem2 + f[len(stem1):]
        s, t = int(m.group(1)), int(m.group(2))
        result["strategies"].append((s, t, pass_variance(images, f, other, spp), float(np.mean(images.read(f)[0]))))
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default="", help="comma-separated, from: " + ", ".join(et.SCENES))
    ap.add_argument("--spp-bdpt", type=int, default=64, help="passes of each bdpt render")
    ap.add_argument("--spp-pcbpt", type=int, default=16, help="passes of each pcbpt render")
    ap.add_argument("--quick", action="store_true", help="the Cornell box at 64 x 36 pixels, 8 / 4 passes (CI)")
    ap.add_argument("--renders", default="", help="keep the renders in this folder (default: a temporary one)")
    ap.add_argument("--reuse", action="store_true", help="with --renders: render only what is missing")
    ap.add_argument("--out", default=os.path.join(et.ROOT, "docs", "results"), help="output folder")
    ap.add_argument("--build", default=os.path.join(et.ROOT, "build"), help="build folder with lightpath and exr2npy")
    ap.add_argument("--shared", default=os.path.join(et.ROOT, "..", "shared"), help="the shared folder")
    ap.add_argument("--threads", type=int, default=0, help="render threads (default: all cores)")
    ap.add_argument("--pcbpt-param", action="append", default=[], metavar="NAME=VALUE",
                    help="a parameter of pcbpt's renders (repeatable), e.g. misCounts=64; autoSelect=false unless given")
    args = ap.parse_args()
    measured = et.commit()
    started = datetime.datetime.now()
    scenes = args.scenes.split(",") if args.scenes else (["cornell-box"] if args.quick else THESIS_SCENES)
    unknown = [s for s in scenes if s not in et.SCENES]
    if unknown:
        et.fail("unknown scene %s (have: %s)" % (", ".join(unknown), ", ".join(et.SCENES)))
    # The split needs the cache's part: pcbpt without autoSelect (which may choose no cache),
    # unless the parameters say otherwise.
    if not any(p.startswith("autoSelect=") for p in args.pcbpt_param):
        args.pcbpt_param.append("autoSelect=false")
    spp = {"bdpt": 8, "pcbpt": 4} if args.quick else {"bdpt": args.spp_bdpt, "pcbpt": args.spp_pcbpt}
    if min(spp.values()) < 1:
        et.fail("--spp-bdpt and --spp-pcbpt must be at least 1")
    defines = ["width=64", "height=36"] if args.quick else []
    exe = os.path.join(args.build, "lightpath")
    if not os.access(exe, os.X_OK):
        et.fail("no lightpath executable at %s (use --build)" % exe)
    os.makedirs(args.out, exist_ok=True)
    results = {}
    with tempfile.TemporaryDirectory() as scratch:
        images = et.Images(args.build, scratch)
        render_dir = args.renders or scratch
        os.makedirs(render_dir, exist_ok=True)
        for scene in scenes:
            scene_file = os.path.join(args.shared, "scenes", et.SCENES[scene][0])
            if not os.path.isfile(scene_file):
                et.fail("no scene file %s" % scene_file)
            for seed in (1, 2):  # the integrators alternate, so that machine drift hits both
                for integrator in ("bdpt", "pcbpt"):
                    out = os.path.join(render_dir, "%s-%s-%d.exr" % (scene, integrator, seed))
                    if not (args.reuse and os.path.isfile(out)):
                        print("error_split: %s %s seed %d, %d spp" % (scene, integrator, seed, spp[integrator]), flush=True)
                        render(exe, scene_file, integrator, spp[integrator], seed, args.threads, defines, out,
                               args.pcbpt_param if integrator == "pcbpt" else ())
            results[scene] = {i: split(images, os.path.join(render_dir, "%s-%s-1" % (scene, i)),
                                       os.path.join(render_dir, "%s-%s-2" % (scene, i)), i, spp[i])
                              for i in ("bdpt", "pcbpt")}
    wall = (datetime.datetime.now() - started).total_seconds()
    write(args.out, scenes, results, spp, defines, measured, wall, args.pcbpt_param)
    print(open(os.path.join(args.out, "error-split.md")).read())


def fmt(x):
    return "%.3g" % x if math.isfinite(x) else "nan"


def write(out, scenes, results, spp, defines, measured, wall, params=()):
    lines = ["# Where the error comes from: inner paths and boundary strategies", "",
             "- date: %s UTC" % datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"),
             "- machine: %s" % et.machine(), "- commit: %s" % measured,
             "- the whole run took %.1f min" % (wall / 60.0),
             "- renders: bdpt %d spp, pcbpt %d spp, seeds 1 and 2, `--strategies`%s; the bench files' other settings" % (
                 spp["bdpt"], spp["pcbpt"], (", -D " + " -D ".join(defines)) if defines else ""),
             "- pcbpt's parameters: %s" % (", ".join(params) if params else "its defaults"),
             "- V: the variance of one pass, spp * mean((X_1 - X_2)^2) / 2, over the squared mean of the whole "
             "image (so V of the image is the nRMSE^2 of a one-pass render); tools/bench/error_split.py", ""]
    lines += ["| scene | integrator | s / pass | V image | V inner | V boundary | boundary share of V | inner share of the image |",
              "|---|---|---|---|---|---|---|---|"]
    for scene in scenes:
        for i in ("bdpt", "pcbpt"):
            r = results[scene][i]
            m2 = r["mean"] ** 2
            lines.append("| %s | %s | %.3f | %s | %s | %s | %.2f | %.2f |" % (
                scene, i, r["seconds"], fmt(r["all"] / m2), fmt(r["inner"] / m2), fmt(r["boundary"] / m2),
                r["boundary"] / (r["inner"] + r["boundary"]), r["inner_mean"] / r["mean"]))
    lines += ["", "Predicted from these: the equal-time ratio E_B/E_P = sqrt(V_bdpt s_bdpt / (V_pcbpt s_pcbpt)), "
              "and at equal passes sqrt(V_bdpt / V_pcbpt) (what pcbpt would reach if its pass cost bdpt's).", "",
              "| scene | pass cost pcbpt / bdpt | E_B/E_P all, equal time | inner, equal time | all, equal passes | inner, equal passes | boundary V, pcbpt / bdpt | all, equal time, values clamped at 1 |",
              "|---|---|---|---|---|---|---|---|"]
    for scene in scenes:
        b, p = results[scene]["bdpt"], results[scene]["pcbpt"]
        cost = p["seconds"] / b["seconds"]
        lines.append("| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |" % (
            scene, cost, math.sqrt(b["all"] / (p["all"] * cost)), math.sqrt(b["inner"] / (p["inner"] * cost)),
            math.sqrt(b["all"] / p["all"]), math.sqrt(b["inner"] / p["inner"]), p["boundary"] / b["boundary"],
            math.sqrt(b["clamped"] / (p["clamped"] * cost))))
    lines += ["", "The strategies with the largest variance in bdpt (paths of at most 5 segments; longer ones are only "
              "in the parts), with pcbpt's variance of the same strategy: V over the image's squared mean, and the "
              "strategy's weighted share of the image's mean.", "",
              "| scene | (s, t) | V bdpt | V pcbpt | share of the image |", "|---|---|---|---|---|"]
    for scene in scenes:
        b, p = results[scene]["bdpt"], results[scene]["pcbpt"]
        pv = {(s, t): v for s, t, v, _ in p["strategies"]}
        m2 = b["mean"] ** 2
        for s, t, v, mean in sorted(b["strategies"], key=lambda x: -x[2])[:5]:
            lines.append("| %s | (%d, %d) | %s | %s | %.3f |" % (scene, s, t, fmt(v / m2),
                                                                 fmt(pv.get((s, t), float("nan")) / p["mean"] ** 2),
                                                                 mean / b["mean"]))
    with open(os.path.join(out, "error-split.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(out, "error-split.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["scene", "integrator", "seconds_per_pass", "v_all", "v_inner", "v_boundary", "inner_share",
                    "predicted_all", "predicted_inner"])
        for scene in scenes:
            b, p = results[scene]["bdpt"], results[scene]["pcbpt"]
            cost = p["seconds"] / b["seconds"]
            for i in ("bdpt", "pcbpt"):
                r = results[scene][i]
                m2 = r["mean"] ** 2
                w.writerow([scene, i, r["seconds"], r["all"] / m2, r["inner"] / m2, r["boundary"] / m2,
                            r["inner_mean"] / r["mean"], math.sqrt(b["all"] / (p["all"] * cost)),
                            math.sqrt(b["inner"] / (p["inner"] * cost))])


if __name__ == "__main__":
    main()
