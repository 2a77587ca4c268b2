#!/usr/bin/env python3
"""The core's folders form layers: a file may include only from its own folder and from folders
below it, so that each layer can be read, tested and changed knowing only what lies beneath.

Usage: check_core_layers.py SRC_CORE_DIR
Prints one line per offending include (file:line) and exits 1; exits 0 when the layers hold.
"""
import os
import re
import sys

# Lowest first. "(root)" are the files directly in src/core (error, log, object, properties,
# stats); they sit above math because properties hold vectors and transforms. Subfolders belong
# to their top folder (emitter/sunsky is emitter).
LAYERS = [
    "math",        # vectors, frames, transforms, warps, distributions, random numbers
    "(root)",      # errors, log, objects, properties, counters
    "geometry",    # the surface hit record
    "xml",         # scene-file parsing and scene-file paths
    "plugin",      # the registry of built-in and loadable plugins
    "image",       # images and their file formats
    "film",        # films and reconstruction filters
    "sampler",
    "texture",
    "bsdf",
    "emitter",     # the emitter interface and every emitter but `area`
    "shape",       # shapes, mesh loaders, and the area emitter that samples them
    "accel",       # Embree
    "sensor",
    "integrator",  # the integrator interface
    "scene",       # the scene and its builder
    "bidir",       # bidirectional path machinery
    "cache",       # PCBPT's importance cache (over bidir's vertices and the scene)
    "render",      # the render loop
]

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCE_SUFFIXES = (".h", ".hpp", ".cpp", ".cc", ".inc")


def layer_of(relative_path):
    parts = relative_path.split("/")
    return "(root)" if len(parts) == 1 else parts[0]


def check(core_dir):
    level = {name: i for i, name in enumerate(LAYERS)}
    top_of_src = set(os.listdir(os.path.dirname(os.path.abspath(core_dir))))
    problems = []
    unknown = set()
    for folder, _, files in os.walk(core_dir):
        for name in sorted(files):
            if not name.endswith(SOURCE_SUFFIXES):
                continue
            path = os.path.join(folder, name)
            rel = os.path.relpath(path, core_dir).replace(os.sep, "/")
            here = layer_of(rel)
            if here not in level:
                unknown.add(here)
                continue
            with open(path, encoding="utf-8", errors="replace") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    where = f"src/core/{rel}:{number}"
                    if ".." in target.split("/"):
                        problems.append(f'{where}: "{target}": include core files by their core/ path')
                        continue
                    if not target.startswith("core/"):
                        first = target.split("/")[0]
                        if "/" in target and first in top_of_src:
                            problems.append(f'{where}: "{target}": the core includes nothing outside src/core')
                        continue  # a file of this folder, such as a .inc table
                    there = layer_of(target[len("core/"):])
                    if there not in level:
                        unknown.add(there)
                        continue
                    if level[there] > level[here]:
                        problems.append(f'{where}: "{target}": {here} may not include {there}, which lies above it '
                                        f"(layers, lowest first: {', '.join(LAYERS)})")
    for name in sorted(unknown):
        problems.append(f'src/core/{name}: folder "{name}" is not in the layer list of '
                        "tests/unit/layers/check_core_layers.py; add it at its level")
    return problems


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    problems = check(sys.argv[1])
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} problem(s) with the core's layers")
        return 1
    print(f"core layers hold: {' < '.join(LAYERS)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
