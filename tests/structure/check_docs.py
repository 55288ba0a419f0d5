#!/usr/bin/python3
"""Every reference the project makes to its own files holds (issue 31: docs that match the
code):

- every docs page named anywhere (docs, READMEs, code comments, scripts, CMake, scenes)
  exists, and when the reference names a section (the page's path followed by ', "Heading"'
  or ' ("Heading")'), the page has a heading, or a paragraph or list item opening in bold or
  a line ending in ':', that contains it;
- every repository path a Markdown file names (`firmware/...`, `formats/...`, `tests/...`,
  ...) exists, as a file or a folder; names with placeholders (<robot>, *, X, NAME) and
  paths under build/ are not paths of the tree.

Exit status 0 when all hold, 1 with every broken reference named (file:line), 2 on a bad
command line.
"""
import argparse
import os
import re
import sys

TOPS = ("firmware", "formats", "codegen", "hal", "host_sim", "calibration", "identification", "apps", "toolchain",
        "tests", "robots", "docs")
SCANNED = (".md", ".cpp", ".hpp", ".h", ".sh", ".cmake", ".txt", ".yaml", ".py")
DOC_REF = re.compile(r'docs/((?:results/)?[A-Za-z0-9_-]+\.md)(?:,? \(?"([^"]+)")?')
PATH = re.compile(r'(?<![A-Za-z0-9_./-])((?:' + "|".join(TOPS) + r')/[A-Za-z0-9_./{},<>*-]*[A-Za-z0-9_/}>*-])')
PLACEHOLDER = re.compile(r'[<>*{}]|/X[._/]|/X$|NAME|DESCRIPTION|/arm\.|/robot\.|\.\.\.|/DIR\b')


def files(root):
    for dirpath, dirnames, names in os.walk(root):
        rel = os.path.relpath(dirpath, root)
        # tests/structure/ holds this check's own fixture and the messages it expects
        if rel.split(os.sep)[0] in ("build", ".git") or "fixture" in rel or rel == os.path.join("tests", "structure"):
            dirnames[:] = []
            continue
        for n in sorted(names):
            if n.endswith(SCANNED) or n == "CMakeLists.txt":
                yield os.path.join(dirpath, n)


BOLD = re.compile(r"^\s*(?:[-*]|\d+\.)?\s*\*\*([^*]+)\*\*")
LABEL = re.compile(r"^([A-Z][^.]{0,60}):\s*$")  # "Limits, stated plainly:" opening a list


def headings(path, cache={}):
    """A page's headings and the bold labels that open its paragraphs and list items."""
    if path not in cache:
        found = []
        with open(path, encoding="utf-8") as f:
            for line in f:
                if line.startswith("#"):
                    found.append(line.lstrip("#").strip())
                elif m := BOLD.match(line) or LABEL.match(line):
                    found.append(m.group(1))
        cache[path] = found
    return cache[path]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", help="the repository root")
    root = parser.parse_args().root
    problems = []
    refs = paths = 0
    for path in files(root):
        rel = os.path.relpath(path, root)
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = f.readlines()
        for number, line in enumerate(lines, 1):
            for m in DOC_REF.finditer(line):
                refs += 1
                page = os.path.join(root, "docs", m.group(1))
                if not os.path.isfile(page):
                    problems.append(f"{rel}:{number}: docs/{m.group(1)} does not exist")
                elif m.group(2) and not any(m.group(2) in h for h in headings(page)):
                    problems.append(f"{rel}:{number}: docs/{m.group(1)} has no section \"{m.group(2)}\"")
            if not rel.endswith(".md"):
                continue
            for m in PATH.finditer(line):
                p = m.group(1).rstrip(".")
                if line[m.end():m.end() + 1] == "$":  # a shell variable completes it
                    continue
                if p.startswith("docs/") and p.endswith(".md"):  # checked as a page above
                    continue
                if PLACEHOLDER.search(p) or p.startswith("tests/") and "build" in line[: m.start()][-20:]:
                    continue
                paths += 1
                full = os.path.join(root, p)
                if not (os.path.exists(full) or any(os.path.exists(full + e) for e in (".hpp", ".cpp", ".md", ".yaml"))):
                    problems.append(f"{rel}:{number}: {p} does not exist")
    for p in problems:
        print(f"check_docs: {p}", file=sys.stderr)
    print(f"check_docs: {refs} references to docs pages and {paths} paths in Markdown checked")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
