#!/usr/bin/env python3
"""Throughput of two lightpath builds side by side: samples/s, rays/s and scene load time.

Not a test: the numbers depend on the machine and its load. For every shared bench file
(../shared/scenes/*/bench*.xml) and integrator, the baseline build and the new build render in
turn (base, new, base, new, ...) so that drifts of the machine's speed hit both alike; ratios are
taken round by round and their median is reported with the range. Samples/s and rays/s come from
each render's statistics block (render time only); the load time is the process's wall time
minus its render time (parsing, meshes, textures, plugins, Embree build). Each scene renders at
the spp of SPP below (pcbpt at a quarter, at least 1), with the bench file's other settings.

  tools/bench/throughput.py --base DIR --build DIR [--shared DIR] [--scenes a,b]
                            [--integrators path,bdpt,pcbpt] [--rounds R] [--threads T] [--out FILE]

--base is the build folder of the baseline (e.g. main at a given commit, built in a git worktree:
`git worktree add ../base <commit> && cmake -S ../base -B ../base/build && cmake --build
../base/build -j2`), --build that of the working tree. The Markdown table goes to standard output
and, with --out, into that file (docs/results/throughput.md), headed by the machine and commits.
"""
import argparse
import datetime
import glob
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from pass_time import render, seconds  # noqa: E402  (one owner for running a render and its statistics)


# Samples per pixel per scene, so that a bdpt render takes a few seconds on 2 cores (the counts of
# the side-by-side comparison with Mitsuba 0.6); other bench files use their own default.
SPP = {"cornell-box": 32, "veach-ajar": 16, "living-room-2": 8, "dining-room": 32, "dining-room-arealight": 32,
       "veach-bidir": 16, "veach-mis": 64}


def bench_files(shared, names):
    """(name, path, spp) of every bench*.xml: "dining-room", "dining-room-arealight", ..."""
    found = []
    for path in sorted(glob.glob(os.path.join(shared, "scenes", "*", "bench*.xml"))):
        scene = os.path.basename(os.path.dirname(path))
        suffix = os.path.basename(path)[len("bench"):-len(".xml")]
        name = scene + suffix
        with open(path, encoding="utf-8") as f:
            m = re.search(r'<default\s+name="spp"\s+value="(\d+)"', f.read())
        found.append((name, path, SPP.get(name, int(m.group(1)) if m else 16)))
    if names:
        wanted = names.split(",")
        unknown = [w for w in wanted if w not in [n for n, _, _ in found]]
        if unknown:
            sys.exit("throughput: no bench file named %s (have: %s)" % (", ".join(unknown), ", ".join(n for n, _, _ in found)))
        found = [f for f in found if f[0] in wanted]
    return found


def samples_per_second(stats):
    return float(re.search(r"\(([\d.e+]+) /s\)", stats["camera samples"]).group(1))


def render_began(stats):
    """Seconds from process start to the render, from a build that reports it (else nan)."""
    m = re.search(r"the render began ([\d.e+-]+) s after", stats.get("scene load", ""))
    return float(m.group(1)) if m else float("nan")


def timed_render(exe, scene, integrator, spp, threads, out_dir):
    """One render: (samples/s, rays/s, load seconds, render-began seconds)."""
    start = time.monotonic()
    stats = render(exe, scene, integrator, spp, threads, [], out_dir)
    wall = time.monotonic() - start
    rays = float(re.search(r"\(([\d.e+]+) M/s\)", stats["rays"]).group(1)) * 1e6
    return samples_per_second(stats), rays, wall - seconds(stats, "render time"), render_began(stats)


class Report:
    """The lines of a Markdown report: each printed as it comes, all written to a file at the end."""

    def __init__(self):
        self.lines = []

    def add(self, *lines):
        for line in lines:
            self.lines.append(line)
            print(line, flush=True)

    def write(self, path):
        if path:
            with open(path, "w", encoding="utf-8") as f:
                f.write("\n".join(self.lines) + "\n")


def commit_of(build):
    """The short commit of the source tree a build folder was configured from (or "?")."""
    try:
        with open(os.path.join(build, "CMakeCache.txt"), encoding="utf-8") as f:
            src = re.search(r"^CMAKE_HOME_DIRECTORY:INTERNAL=(.*)$", f.read(), re.M).group(1)
        out = subprocess.run(["git", "-C", src, "describe", "--always", "--dirty"], capture_output=True, text=True)
        return out.stdout.strip() or "?"
    except (OSError, AttributeError):
        return "?"


def machine():
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            m = re.search(r"^model name\s*:\s*(.*)$", f.read(), re.M)
            model = m.group(1) if m else model
    except OSError:
        pass
    return "%s, %d cores" % (model, os.cpu_count() or 0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", required=True, help="build folder of the baseline")
    ap.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"), help="build folder of the working tree")
    ap.add_argument("--shared", default=os.path.join(HERE, "..", "..", "..", "shared"), help="the shared folder")
    ap.add_argument("--scenes", default="", help="comma-separated bench names (default: all)")
    ap.add_argument("--integrators", default="path,bdpt,pcbpt", help="comma-separated integrators")
    ap.add_argument("--rounds", type=int, default=3, help="base/new pairs per scene and integrator")
    ap.add_argument("--threads", type=int, default=0, help="render threads (default: all cores)")
    ap.add_argument("--out", default="", help="also write the table to this Markdown file")
    args = ap.parse_args()

    exes = {}
    for key, build in (("base", args.base), ("new", args.build)):
        exes[key] = os.path.join(build, "lightpath")
        if not os.access(exes[key], os.X_OK):
            sys.exit("throughput: no lightpath executable at %s (use --%s)" % (exes[key], "build" if key == "new" else key))

    report = Report()
    report.add("# Throughput: %s against %s" % (commit_of(args.build), commit_of(args.base)), "",
               "%s; %s; %d rounds in turn per row, threads %s; bench settings at the spp below (pcbpt a quarter)." %
               (datetime.date.today().isoformat(), machine(), args.rounds, args.threads or "all"), "",
               "Ratios are new / base per round: median (min-max); above 1 the new build is faster. Load: the "
               "process's wall time less its render time, median seconds (process start, scene load and writing "
               "the image); first pass: when the new build's render began, from its own statistics.", "",
               "| scene | integrator | spp | samples/s base | samples/s new | new / base | rays/s new / base "
               "| load base [s] | load new [s] | first pass new [s] |",
               "|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as out_dir:
        for name, scene, spp in bench_files(args.shared, args.scenes):
            for integrator in args.integrators.split(","):
                n = max(1, spp // 4) if integrator == "pcbpt" else spp
                got = {"base": [], "new": []}
                for _ in range(args.rounds):
                    for key in ("base", "new"):
                        got[key].append(timed_render(exes[key], scene, integrator, n, args.threads, out_dir))
                ratio = [new[0] / base[0] for base, new in zip(got["base"], got["new"])]
                rays = [new[1] / base[1] for base, new in zip(got["base"], got["new"])]
                med = {k: [statistics.median(r[i] for r in v) for i in range(4)] for k, v in got.items()}
                row = "| %s | %s | %d | %.0f | %.0f | %.3f (%.3f-%.3f) | %.3f | %.2f | %.2f | %.2f |" % (
                    name, integrator, n, med["base"][0], med["new"][0], statistics.median(ratio), min(ratio),
                    max(ratio), statistics.median(rays), med["base"][2], med["new"][2], med["new"][3])
                report.add(row)
    report.write(args.out)


if __name__ == "__main__":
    main()
