# SPDX-License-Identifier: MIT
"""Doxygen input filter of the headers: the doc comments are Doxygen already; this renders the
machine-readable tags (qctools.tags, docs/header_tags.md) as what a reader wants to see:

    \\param[in] q \\qc{n*4,unit} ...   ->   \\param[in] q <em>[n x 4; unit quaternions]</em> ...
    \\qcfn{huge_n}                     ->   \\note A count too large to allocate fails ...

Enum sets are spelled out with links (\\qc{enum:QC_DIFF_*} -> one of ::QC_DIFF_FORWARD, ...).
Line breaks are kept, so Doxygen's warnings point at the header's own lines. Of a docs/ page
only the leading licence comment is blanked, so that its first heading is the page's title.

Usage: python3 -m qctools.doxyfilter <file>  (prints the filtered text)."""
import re
import sys

from qctools import header as qcheader
from qctools import tags as qctags


def render_text(text, constants):
    def param_tag(m):
        note = qctags.render(qctags.Tag(m.group(1)), constants)
        return "<em>%s</em>" % note if note else ""

    def fn_tag(m):
        return "\\note " + qctags.render_fn(qctags.FnTag(m.group(1)))

    text = qctags.TAG_RE.sub(param_tag, text)
    return qctags.FN_TAG_RE.sub(fn_tag, text)


def main(path):
    text = open(path, encoding="utf-8").read()
    if path.endswith(".md"):
        # the licence line comes first in every page; Doxygen takes a page's title from its
        # first line, so the line is blanked (line numbers of warnings stay right)
        text = re.sub(r"\A<!--\s*SPDX-License-Identifier:[^>]*-->", "", text)
        sys.stdout.write(text)
        return
    constants = qcheader.read_all(path).constants if "\\qc{" in text else []
    sys.stdout.write(render_text(text, constants))


if __name__ == "__main__":
    main(sys.argv[1])
