# SPDX-License-Identifier: MIT
"""The repository stands alone: its manual and comments point only inside it.

    python3 -m qctools.refcheck          check the tree (CTest docs_references); exit 1 on a finding

1. Links: in the headers, the docs/ pages, the READMEs and the sources of src/ and tests/,
   every Markdown link and every repository path written in the text (`docs/math.md`, tests/algebra/...) names a file or
   folder that exists, and every Doxygen \\ref names a page, section, group or declaration.
2. Internal references: in the headers, docs/, the READMEs, tests/, bindings/, examples/,
   bench/ and tools/ nothing refers to the development machine or its process: no '@@'
   markers, no MATH.md, ../shared or seed/ paths, no issue numbers, no "closing note".
3. Timings: comments of the sources in tests/, bindings/, examples/ and bench/ quote no
   measured durations (ns, us, ms); measurements live in bench/results/ and docs/.
"""
import glob
import os
import re
import sys

from qctools import ROOT

PAGES = ["include/*.h", "include/*.h.in", "docs/*.md", "README.md", "bindings/python/README.md",
         "src/*/*.[ch]pp", "tests/*/*.[ch]", "tests/*/*.cpp", "tests/*/*.py", "tests/*/*.f90"]
TEXT_TREES = ["include", "docs", "tests", "bindings", "examples", "bench", "tools"]
TEXT_FILES = ["README.md"]
CODE_TREES = ["tests", "bindings", "examples", "bench"]
SOURCE_EXT = {".c", ".h", ".cpp", ".hpp", ".f90", ".py", ".sh", ".txt", ".cmake", ".in", ".md",
              ".gp", ".toml", ""}
TOP = {"include", "src", "docs", "tests", "bindings", "examples", "bench", "abi", "scripts",
       "tools", "cmake", ".ci"}

# what must not appear (the pattern is assembled so that this file does not match itself)
INTERNAL = [
    (re.compile("@" + "@"), "an internal '@" + "@' marker"),
    (re.compile(r"\bMATH" + r"\.md\b"), "a reference to the development notes (MATH" + ".md)"),
    (re.compile(r"\.\./" + r"shared\b"), "a path outside the repository (../" + "shared)"),
    (re.compile(r"/" + r"work/"), "a path of the development machine"),
    (re.compile(r"\bseed/|000_b0544847"), "a path of the notes' text file (cite the publication)"),
    (re.compile(r"\bclosing" + r" note\b", re.I), "a reference to the development process"),
    (re.compile(r"\bissues?\b(?![-_.]?[a-z])", re.I), "a reference to an issue of the development process"),
]
TIMING = re.compile(r"\b\d+(?:\.\d+)?(?:\s*-\s*\d+(?:\.\d+)?)?\s?(?:ns|us|µs|ms)\b(?!/)")


def files(trees, exts=None):
    out = []
    for t in trees:
        for dirpath, dirnames, names in os.walk(os.path.join(ROOT, t)):
            dirnames[:] = [d for d in dirnames if d not in ("__pycache__", "corpus", "results")
                           and not d.startswith("build")]
            for n in names:
                if exts is None or os.path.splitext(n)[1] in exts:
                    out.append(os.path.join(dirpath, n))
    return sorted(out)


def rel(path):
    return os.path.relpath(path, ROOT)


def doxygen_ids():
    """Names a \\ref may use: page and section ids of docs/, groups and sections of the
    headers, and every declared qc_ / QC_ name."""
    ids = set()
    for p in glob.glob(os.path.join(ROOT, "docs", "*.md")):
        t = open(p, encoding="utf-8").read()
        ids |= set(re.findall(r"\{#(\w+)\}", t))
        ids |= set(re.findall(r"\\(?:page|section|subsection|anchor)\s+(\w+)", t))
        if re.search(r"\{#mainpage\}", t):
            ids.add("index")
    for pat in ("include/*.h", "include/*.h.in"):
        for p in glob.glob(os.path.join(ROOT, pat)):
            t = open(p, encoding="utf-8").read()
            ids |= set(re.findall(r"\\(?:defgroup|section|subsection|anchor|page)\s+(\w+)", t))
            ids |= set(re.findall(r"\b(?:qc|QC)_\w+", t))
            ids.add(os.path.basename(p).replace(".h.in", ".h"))
    return ids


def check_links(problems):
    ids = doxygen_ids()
    for pat in PAGES:
        for path in sorted(glob.glob(os.path.join(ROOT, pat))):
            text = open(path, encoding="utf-8").read()
            base = os.path.dirname(path)
            for ln, line in enumerate(text.split("\n"), 1):
                where = "%s:%d" % (rel(path), ln)
                # Markdown links live in pages and Doxygen comments; in code `a[i](b)` is a call
                markdown = path.endswith((".md", ".h", ".h.in"))
                for target in re.findall(r"\]\(([^)\s]+)\)", line) if markdown else ():
                    if re.match(r"^[a-z]+:", target) or target.startswith("#"):
                        continue
                    t = target.split("#")[0]
                    if not os.path.exists(os.path.normpath(os.path.join(base, t))):
                        problems.append("%s: link to %s, which does not exist" % (where, target))
                for m in re.finditer(r"(?<![\w./-])((?:%s)/[\w./+-]*)" % "|".join(
                        re.escape(d) for d in sorted(TOP)), line):
                    p = m.group(1).rstrip(".,;:)")
                    tail = line[m.end():m.end() + 1]
                    if tail in ("<", "*", "{", "$") or p.endswith("/_") or "X" in os.path.basename(p):
                        continue  # a pattern (tests/fuzz/corpus/<harness>/), not a path
                    if not os.path.exists(os.path.join(ROOT, p)):
                        problems.append("%s: %s does not exist in the repository" % (where, p))
                for r in re.findall(r"\\ref\s+(\w+(?:\.h)?)", line):
                    if r not in ids:
                        problems.append("%s: \\ref %s names no page, section or declaration"
                                        % (where, r))


def check_internal(problems):
    paths = files(TEXT_TREES, SOURCE_EXT) + [os.path.join(ROOT, f) for f in TEXT_FILES]
    for path in paths:
        if path == os.path.abspath(__file__):
            continue
        try:
            text = open(path, encoding="utf-8").read()
        except (UnicodeDecodeError, IsADirectoryError):
            continue
        lines = text.split("\n")
        for ln, line in enumerate(lines, 1):
            # a phrase broken over two lines counts too (comment markers between them dropped)
            nxt = re.sub(r"^\s*(?:[*#!]|//)?\s*", "", lines[ln]) if ln < len(lines) else ""
            for pat, what in INTERNAL:
                m = pat.search(line) or pat.search(line.rstrip() + " " + nxt)
                if m and (m.start() < len(line.rstrip()) or pat.search(line)):
                    problems.append("%s:%d: %s: %s" % (rel(path), ln, what, line.strip()[:90]))


COMMENT = {".c": "c", ".h": "c", ".cpp": "c", ".hpp": "c", ".f90": "!", ".py": "#", ".sh": "#",
           ".txt": "#", ".cmake": "#", ".gp": "#", "": "#"}


def comments(text, style):
    """(line number, comment text) of a source file."""
    out = []
    if style == "c":
        for m in re.finditer(r"/\*.*?\*/|//[^\n]*|\"(?:\\.|[^\"\\\n])*\"", text, re.S):
            if m.group(0).startswith('"'):
                continue
            out.append((text.count("\n", 0, m.start()) + 1, m.group(0)))
    else:
        for ln, line in enumerate(text.split("\n"), 1):
            m = re.search(r"(?:^|\s)%s(.*)$" % re.escape(style), line)
            if m:
                out.append((ln, m.group(1)))
    return out


def check_timings(problems):
    for path in files(CODE_TREES, set(COMMENT)):
        try:
            text = open(path, encoding="utf-8").read()
        except UnicodeDecodeError:
            continue
        style = COMMENT[os.path.splitext(path)[1]]
        for ln, c in comments(text, style):
            m = TIMING.search(c)
            if m:
                problems.append("%s:%d: a measured duration in a comment (%s): measurements "
                                "belong in bench/results/ and docs/" % (rel(path), ln, m.group(0)))


def main(argv):
    problems = []
    check_links(problems)
    check_internal(problems)
    check_timings(problems)
    for p in problems:
        print(p)
    print("refcheck: %d problem%s" % (len(problems), "" if len(problems) == 1 else "s"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
