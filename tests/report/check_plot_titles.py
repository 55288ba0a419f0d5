#!/usr/bin/python3
"""Renders a tauguard-sim plot script (DIR/<scene>_plots.gp) as SVG with gnuplot and checks
that every title, legend entry and axis label of the script appears in the drawing exactly as
written: gnuplot's enhanced text would turn the _v of time_variant into a subscript, and in
SVG that shows as the text split into pieces without the underscore.

Exit status 0 when every text is found, 1 otherwise (each missing one printed), 2 on a bad
command line.
"""
import argparse
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

SVG_TEXT = "{http://www.w3.org/2000/svg}text"


def quoted_after(keyword, script):
    """Every gnuplot single-quoted string after `keyword` ('' inside is a quote)."""
    return [m.replace("''", "'") for m in re.findall(keyword + r"\s+'((?:[^']|'')*)'", script)]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("script", help="DIR/<scene>_plots.gp, as tauguard-sim wrote it")
    args = parser.parse_args()
    if not os.path.isfile(args.script):
        print(f"check_plot_titles: no script {args.script}", file=sys.stderr)
        return 2
    with open(args.script) as f:
        script = f.read()
    expected = set(quoted_after("title", script) + quoted_after("xlabel", script) + quoted_after("ylabel", script))
    outputs = [m.replace("''", "'") + "svg" for m in re.findall(r"set output '((?:[^']|'')*)'\.format", script)]
    if not expected or not outputs:
        print("check_plot_titles: the script has no titles or no outputs", file=sys.stderr)
        return 1
    subprocess.run(["gnuplot", "-e", "format='svg'", args.script], check=True)
    drawn = set()
    for svg in outputs:
        for text in ET.parse(svg).getroot().iter(SVG_TEXT):
            drawn.add("".join(text.itertext()))
    missing = sorted(expected - drawn)
    for m in missing:
        print(f"check_plot_titles: FAIL: '{m}' is not drawn as written", file=sys.stderr)
    print(f"check_plot_titles: {len(expected) - len(missing)} of {len(expected)} texts drawn as written in {len(outputs)} SVG files")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
