# SPDX-License-Identifier: MIT
"""Doxygen input filter for include/quatcalc.h: the header documents every declaration with a
plain C comment just before it (C89 style, no Doxygen markup); this turns those comments into
Doxygen comments so that the HTML shows them and undocumented API is reported:
  - the first comment becomes the file's documentation;
  - a comment right before QC_API, typedef or #define becomes that declaration's /** */;
  - a comment after a #define on the same line becomes /**< */;
  - < and > in converted comments are escaped (qc_<op>_n is not an HTML tag), and so are
    Doxygen's command characters \\ and @.
Usage: python3 -m qctools.doxyfilter <file>  (prints the filtered text)."""
import re
import sys


def escape(body):
    body = (body.replace("\\", "\\\\").replace("@", "\\@").replace("<", "&lt;")
            .replace(">", "&gt;").replace("#", "\\#").replace("%", "\\%"))
    # "eq. 3" and "e.g. x" must not end the brief description (JAVADOC_AUTOBRIEF)
    return re.sub(r"\b(eq|eqs|e\.g|i\.e|etc|vs|cf)\. ", r"\1.\\ ", body)


def main(path):
    text = open(path, encoding="utf-8").read()
    out, pos, first = [], 0, True
    tok = re.compile(r"/\*.*?\*/", re.S)
    for m in tok.finditer(text):
        out.append(text[pos:m.start()])
        c = m.group(0)
        body = c[2:-2]
        after = text[m.end():]
        line_start = text.rfind("\n", 0, m.start()) + 1
        before_on_line = text[line_start:m.start()]
        if "@@SECTION" in c or body.lstrip().startswith("="):
            out.append(c)
        elif first:
            out.append("/** \\file quatcalc.h\n" + escape(body) + "*/")
        elif re.match(r"\s*#\s*define\s+\w+", before_on_line):
            out.append("/**<" + escape(body) + "*/")
        elif re.match(r"\s*(QC_API\b|typedef\b|#\s*define\b)", after):
            out.append("/**" + escape(body) + "*/")
        else:
            out.append(c)
        first = False
        pos = m.end()
    out.append(text[pos:])
    text = "".join(out)
    # the export marker's definitions get a line of their own documentation
    text = re.sub(r"(?m)^(#\s*define QC_API\b)", r"/** Marks the exported functions. */\n\1", text)
    text = share_docs(text)
    sys.stdout.write(document_runs(text))


def share_docs(text):
    """A QC_API declaration on the line right after another one, with no comment of its own,
    shares that one's comment (the header documents qc_jacobian_x and qc_x_j together)."""
    lines, out, prev_name, in_decl = text.split("\n"), [], None, False
    for i, l in enumerate(lines):
        m = re.match(r"QC_API\s.*?\b(qc_\w+)\s*\(", l)
        if m:
            prev = out[-1] if out else ""
            if prev_name and not prev.rstrip().endswith("*/") and prev.strip():
                out.append("/** \\copydoc %s */" % prev_name)
            documented = prev.rstrip().endswith("*/") or (prev_name and prev.strip())
            prev_name = m.group(1) if documented else None
        elif not l.strip() or l.lstrip().startswith(("/*", "#", "typedef")):
            if not l.strip() or not l.startswith(" "):
                prev_name = None if not l.strip() else prev_name
        out.append(l)
    return "\n".join(out)


def document_runs(text):
    """A #define without a comment of its own continues the run documented above it (the
    header documents a list of values once); one right under a section banner, and a typedef
    there, take the banner's title."""
    lines, banner, prev_doc, prev_kind = text.split("\n"), "", None, None
    out = []
    for i, l in enumerate(lines):
        b = re.match(r"\s*\*\s+([A-Z][^=*]*?)\s*$", l)
        if b and i > 0 and "====" in lines[i - 1]:
            banner, prev_kind = b.group(1).strip(), "banner"
        d = re.match(r"#\s*define\s+(QC_\w+)\s+\S", l)
        if d and d.group(1) != "QC_API":
            if "/*" in l:
                prev_doc = d.group(1)
            elif i > 0 and lines[i - 1].rstrip().endswith("*/") and "/**" in "\n".join(lines[max(0, i - 30):i]) \
                    and prev_kind == "doc":
                prev_doc = d.group(1)
            elif prev_kind == "define" and prev_doc:
                l += " /**< One of the values documented at " + prev_doc + ". */"
            elif banner:
                l += " /**< " + banner + ". */"
                prev_doc = d.group(1)
            prev_kind = "define"
        elif re.match(r"typedef\s+\w+\s+\w+\s*;", l) and prev_kind == "banner" and banner:
            out.append("/** " + banner + ": the type of the values below. */")
            prev_kind = "other"
        elif l.strip().endswith("*/") and "/**" in l or l.strip().endswith("*/"):
            prev_kind = "doc" if prev_kind != "banner" or "====" not in l else "banner"
        elif l.strip() and not l.lstrip().startswith("*") and not l.lstrip().startswith("/*"):
            prev_kind = "other"
        out.append(l)
    return "\n".join(out)


if __name__ == "__main__":
    main(sys.argv[1])
