#!/usr/bin/env python3
"""How throughput scales with the thread count and the image size, for one lightpath build.

Not a test: the numbers depend on the machine and its load. Two tables, Markdown:
  1. threads: every shared bench file (../shared/scenes/*/bench*.xml) and integrator renders with
     one thread and with all of them (-p 1, -p N) in turn, R rounds; samples/s of each from the
     statistics block (render time only), the median of the per-round ratios N threads / one.
  2. resolution: one scene (veach-ajar by default) at 256x256, 640x360 and 1280x720 at the same
     spp, in turn, R rounds; samples/s, and the cost per sample relative to 1280x720.

  tools/bench/scaling.py [--build DIR] [--shared DIR] [--scenes a,b] [--integrators path,bdpt]
                         [--rounds R] [--res-scene NAME] [--out FILE]
"""
import argparse
import os
import statistics
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from pass_time import render  # noqa: E402  (one owner for running a render and its statistics)
from throughput import Report, bench_files, commit_of, machine, samples_per_second  # noqa: E402

RESOLUTIONS = [(256, 256), (640, 360), (1280, 720)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"), help="build folder with lightpath")
    ap.add_argument("--shared", default=os.path.join(HERE, "..", "..", "..", "shared"), help="the shared folder")
    ap.add_argument("--scenes", default="", help="comma-separated bench names (default: all)")
    ap.add_argument("--integrators", default="path,bdpt", help="comma-separated integrators")
    ap.add_argument("--rounds", type=int, default=2, help="rounds per row")
    ap.add_argument("--res-scene", default="veach-ajar", help="the bench file of the resolution table")
    ap.add_argument("--res-spp", type=int, default=4, help="spp of the resolution table")
    ap.add_argument("--out", default="", help="also write the tables to this Markdown file")
    args = ap.parse_args()

    exe = os.path.join(args.build, "lightpath")
    if not os.access(exe, os.X_OK):
        sys.exit("scaling: no lightpath executable at %s (use --build)" % exe)
    cores = os.cpu_count() or 1
    report = Report()
    report.add("# Scaling: threads and image size (%s)" % commit_of(args.build), "",
               "%s; %d rounds in turn per row; samples/s from each render's statistics (render time only)." %
               (machine(), args.rounds), "",
               "## Threads: %d against 1" % cores, "",
               "| scene | integrator | spp | samples/s, 1 thread | samples/s, %d threads | ratio (min-max) |" % cores,
               "|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as out_dir:
        for name, scene, spp in bench_files(args.shared, args.scenes):
            for integrator in args.integrators.split(","):
                n = max(1, spp // 4) if integrator == "pcbpt" else spp
                one, many = [], []
                for _ in range(args.rounds):
                    one.append(samples_per_second(render(exe, scene, integrator, n, 1, [], out_dir)))
                    many.append(samples_per_second(render(exe, scene, integrator, n, cores, [], out_dir)))
                ratios = [m / o for o, m in zip(one, many)]
                row = "| %s | %s | %d | %.0f | %.0f | %.2f (%.2f-%.2f) |" % (
                    name, integrator, n, statistics.median(one), statistics.median(many), statistics.median(ratios),
                    min(ratios), max(ratios))
                report.add(row)

        scene = dict((n, p) for n, p, _ in bench_files(args.shared, args.res_scene))[args.res_scene]
        report.add("", "## Image size: %s at %d spp, all threads" % (args.res_scene, args.res_spp), "",
                   "| integrator | " + " | ".join("samples/s at %dx%d" % r for r in RESOLUTIONS) +
                   " | " + " | ".join("cost per sample at %dx%d / at %dx%d" % (r + RESOLUTIONS[-1]) for r in RESOLUTIONS[:-1]) + " |",
                   "|---|" + "---|" * (2 * len(RESOLUTIONS) - 1))
        for integrator in args.integrators.split(","):
            rates = {r: [] for r in RESOLUTIONS}
            for _ in range(args.rounds):
                for r in RESOLUTIONS:
                    stats = render(exe, scene, integrator, args.res_spp, 0, ["width=%d" % r[0], "height=%d" % r[1]], out_dir)
                    rates[r].append(samples_per_second(stats))
            med = {r: statistics.median(v) for r, v in rates.items()}
            row = "| %s | " % integrator + " | ".join("%.0f" % med[r] for r in RESOLUTIONS) + " | " + \
                  " | ".join("%.3f" % (med[RESOLUTIONS[-1]] / med[r]) for r in RESOLUTIONS[:-1]) + " |"
            report.add(row)
    report.write(args.out)


if __name__ == "__main__":
    main()
