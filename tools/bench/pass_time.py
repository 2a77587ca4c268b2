#!/usr/bin/env python3
"""PCBPT pass time against BDPT pass time on the shared bench scenes, side by side in one run.

Not a test: the numbers depend on the machine and its load. For each scene the two integrators
render in turn (bdpt, pcbpt, bdpt, pcbpt, ...) so that drifts of the machine's speed hit both
alike; a pass's time is the statistics block's render time (scene loading excluded) over the
passes. Prints, per scene, the median pass times, the median of the per-round ratios pcbpt/bdpt,
pcbpt's time split per pass (emitter paths, cache paths, CDF build, pixels) and its cache
(records, pool vertices, memory, shadow rays), as a Markdown table.

  tools/bench/pass_time.py [--build DIR] [--shared DIR] [--scenes a,b] [--spp N] [--rounds R]
                           [--threads T] [--res WxH] [--define name=value ...]

Defaults: every bench.xml of ../shared/scenes plus living-room-2/bench-slit.xml, 4 spp, 3 rounds,
all cores, the bench files' own resolution; pcbpt at its defaults (M = 100, K = 10,
C = 0.04 W H, 6 neighbours) without autoSelect (which may choose no cache: this measures the
cache's pass).
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def scene_files(shared, names):
    scenes_dir = os.path.join(shared, "scenes")
    found = []
    for name in sorted(os.listdir(scenes_dir)):
        bench = os.path.join(scenes_dir, name, "bench.xml")
        if os.path.isfile(bench):
            found.append((name, bench))
        slit = os.path.join(scenes_dir, name, "bench-slit.xml")
        if os.path.isfile(slit):
            found.append((name + "-slit", slit))
    if names:
        wanted = names.split(",")
        unknown = [w for w in wanted if w not in dict(found)]
        if unknown:
            sys.exit("pass_time: no bench scene named %s (have: %s)" % (", ".join(unknown), ", ".join(n for n, _ in found)))
        found = [(n, f) for n, f in found if n in wanted]
    return found


def render(exe, scene, integrator, spp, threads, defines, out_dir):
    """Runs one render; returns the statistics block as a dict of name -> text."""
    cmd = [exe, "-i", integrator, "--spp", str(spp), "-z", "-o", os.path.join(out_dir, integrator + ".exr"), scene]
    if threads:
        cmd[1:1] = ["-p", str(threads)]
    for d in defines:
        cmd[1:1] = ["-D", d]
    if integrator == "pcbpt":
        cmd[1:1] = ["-P", "autoSelect=false"]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("pass_time: %s failed (exit %d):\n%s" % (" ".join(cmd), run.returncode, run.stderr[-2000:]))
    stats = {}
    for line in (run.stdout + run.stderr).splitlines():
        m = re.match(r"^  ([A-Za-z][A-Za-z ()-]*?)\s+([-\d.].*)$", line)
        if m:
            stats[m.group(1).strip()] = m.group(2).strip()
    if "render time" not in stats:
        sys.exit("pass_time: no statistics block from %s" % " ".join(cmd))
    return stats


def seconds(stats, key):
    return float(stats[key].split()[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"), help="build folder with lightpath")
    ap.add_argument("--shared", default=os.path.join(HERE, "..", "..", "..", "shared"), help="the shared folder")
    ap.add_argument("--scenes", default="", help="comma-separated scene names (default: all bench scenes)")
    ap.add_argument("--spp", type=int, default=4, help="passes per render")
    ap.add_argument("--rounds", type=int, default=3, help="bdpt/pcbpt pairs per scene")
    ap.add_argument("--threads", type=int, default=0, help="render threads (default: all cores)")
    ap.add_argument("--res", default="", help="WxH instead of the bench file's resolution")
    ap.add_argument("--define", "-D", action="append", default=[], help="scene parameter name=value (both integrators)")
    args = ap.parse_args()

    exe = os.path.join(args.build, "lightpath")
    if not os.access(exe, os.X_OK):
        sys.exit("pass_time: no lightpath executable at %s (use --build)" % exe)
    defines = list(args.define)
    if args.res:
        w, h = args.res.split("x")
        defines += ["width=" + w, "height=" + h]

    print("pcbpt pass time / bdpt pass time, %d spp per render, %d rounds in turn, threads %s, %s" %
          (args.spp, args.rounds, args.threads or "all", " ".join("-D " + d for d in defines) or "bench settings"))
    print()
    print("| scene | bdpt pass [s] | pcbpt pass [s] | pcbpt / bdpt | emitter paths | cache paths | CDF build | pixels "
          "| records | pool | cache MB | cache shadow rays |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as out_dir:
        for name, scene in scene_files(args.shared, args.scenes):
            bdpt, pcbpt, ratios, last = [], [], [], None
            for _ in range(args.rounds):
                b = seconds(render(exe, scene, "bdpt", args.spp, args.threads, defines, out_dir), "render time") / args.spp
                last = render(exe, scene, "pcbpt", args.spp, args.threads, defines, out_dir)
                p = seconds(last, "render time") / args.spp
                bdpt.append(b)
                pcbpt.append(p)
                ratios.append(p / b)
            split = ["%.3f" % (seconds(last, k) / args.spp) for k in
                     ("secondsEmitterPaths", "secondsCachePaths", "secondsCdfBuild", "secondsPixels")]
            print("| %s | %.3f | %.3f | %.2f (%.2f-%.2f) | %s | %s | %s | %s | %s |" % (
                name, statistics.median(bdpt), statistics.median(pcbpt), statistics.median(ratios), min(ratios),
                max(ratios), " | ".join(split), last["cacheRecordsPerPass"], last["poolVerticesPerPass"],
                "%.1f" % float(last["cacheMemoryMB"]), int(int(last["cacheShadowRays"]) / args.spp)), flush=True)
    print()
    print("The split columns are seconds per pass of the last pcbpt render (wall clock, all threads); "
          "records, pool and shadow rays per pass.")


if __name__ == "__main__":
    main()
