# SPDX-License-Identifier: MIT
"""Code blocks of the docs/ pages that the tests compile, so that the manual's examples stay
true. A block is marked by an HTML comment on the line before its fence:

    <!-- snippet: NAME -->
    ```fortran
    ...
    ```

    python3 -m qctools.snippets PAGE NAME OUT    writes the block to OUT (exit 1: no such block)
"""
import os
import re
import sys


def extract(text, name):
    m = re.search(r"<!--\s*snippet:\s*%s\s*-->\s*\n```[\w+-]*\n(.*?)\n```" % re.escape(name), text, re.S)
    return m.group(1) + "\n" if m else None


def main(argv):
    if len(argv) != 4:
        print(__doc__)
        return 2
    code = extract(open(argv[1], encoding="utf-8").read(), argv[2])
    if code is None:
        print("qctools.snippets: no block '%s' in %s" % (argv[2], argv[1]))
        return 1
    old = open(argv[3], encoding="utf-8").read() if os.path.exists(argv[3]) else None
    if old != code:
        with open(argv[3], "w", encoding="utf-8") as fh:
            fh.write(code)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
