#!/usr/bin/python3
"""The project's structure from its own includes (issue 31; docs/layout.md):

- every project header a file outside firmware/ and tests/ includes is written
  "tauguard/<path from the repository root>", and that file exists;
- the top-level folders form floors, bottom up, in the order given by --floors: a file may
  include files of its own folder and of folders below it, never of one above (so there is
  no folder cycle either).

firmware/ includes only firmware/ (its own roots: firmware/ and firmware/generated/). The
robots' files the build generates (<build>/generated/robots/: "<robot>/<robot>_model.hpp",
"<robot>/<robot>_detector.hpp", ..., and the registry "tauguard_robots.hpp";
toolchain/cmake/TauguardRobots.cmake) are firmware-level code outside the source tree, so
any folder may include them by those names. tests/ may include anything. Exit status 0 when both hold, 1 with every offending include named
(file:line), 2 on a bad command line.
"""
import argparse
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
GENERATED_ROBOT = re.compile(r'^(tauguard_robots\.hpp|([A-Za-z_][A-Za-z0-9_]*)/\2_(model|model_fx|model_fx_bounds|detector)\.hpp)$')
SOURCES = (".cpp", ".hpp", ".h", ".inc")


def sources(root, folder):
    for dirpath, _, names in os.walk(os.path.join(root, folder)):
        for name in sorted(names):
            if name.endswith(SOURCES):
                yield os.path.join(dirpath, name)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", help="the repository root")
    parser.add_argument("--floors", required=True,
                        help="the top-level folders bottom up, comma separated; folders on one floor joined by +")
    args = parser.parse_args()
    floors = {}
    for level, group in enumerate(args.floors.split(",")):
        for folder in group.split("+"):
            floors[folder] = level
    problems = []
    edges = {}
    checked = 0
    for folder in floors:
        for path in sources(args.root, folder):
            rel = os.path.relpath(path, args.root)
            with open(path, encoding="utf-8") as f:
                lines = f.readlines()
            for number, line in enumerate(lines, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                checked += 1
                inc = m.group(1)
                where = f"{rel}:{number}: #include \"{inc}\""
                if folder == "firmware":
                    # firmware's own roots; a path into another folder is never right here
                    base = os.path.dirname(path)
                    roots = [base, os.path.join(args.root, "firmware"), os.path.join(args.root, "firmware/generated")]
                    if not any(os.path.isfile(os.path.join(r, inc)) for r in roots):
                        problems.append(f"{where}: not a firmware/ header (firmware includes only firmware)")
                    continue
                if GENERATED_ROBOT.match(inc):
                    continue
                if not inc.startswith("tauguard/"):
                    problems.append(f"{where}: a project header is included as tauguard/<path from the root>")
                    continue
                target = inc[len("tauguard/"):]
                if not os.path.isfile(os.path.join(args.root, target)):
                    problems.append(f"{where}: no such file {target}")
                    continue
                top = target.split("/")[0]
                if top not in floors:
                    problems.append(f"{where}: {top}/ is on no floor (--floors)")
                    continue
                if top != folder:
                    edges.setdefault((folder, top), where)
                    if floors[top] > floors[folder]:
                        problems.append(f"{where}: {folder}/ includes {top}/, a floor above it")
    for p in problems:
        print(f"check_layers: {p}", file=sys.stderr)
    order = sorted(floors, key=lambda f: floors[f])
    print(f"check_layers: {checked} includes in {', '.join(order)}; folder arrows:")
    for (a, b), where in sorted(edges.items(), key=lambda e: (floors[e[0][0]], e[0])):
        print(f"  {a}/ -> {b}/  (e.g. {where})")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
