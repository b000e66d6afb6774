# SPDX-License-Identifier: MIT
"""Tests of the tools themselves: the checks must fail on what they are there to catch.

    python3 -m qctools.selftest        (CTest tools_selftest)
"""
import os
import tempfile
import unittest
import warnings

from qctools import api_table, header, layout, refcheck, tags

GOOD = r"""/** \file t.h
 * \brief A header. */
#include <stddef.h>
#include <stdint.h>
/** Status. */
typedef int32_t qc_status;
#define QC_OK 0 /**< Success. */
#define QC_ERR_NULL_POINTER (-1) /**< NULL. */
#define QC_MODE_A 0 /**< A. */
#define QC_MODE_B 1 /**< B. */
/** \defgroup quatcalc_demo Demo
 * \brief Demo.
 * @{ */
/**
 * \brief Scales q.
 * \param[in]  q    \qc{4,unit} the rotation
 * \param[in]  mode \qc{enum:QC_MODE_*} the mode
 * \param[out] out  \qc{4} the result
 * \retval ::QC_OK               success
 * \retval ::QC_ERR_NULL_POINTER a pointer is NULL
 */
QC_API qc_status qc_demo(const double q[4], int32_t mode, double out[4]);
/** @} */
"""


def write(tmp, text, name="quatcalc.h"):
    path = os.path.join(tmp, name)
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(text)
    return path


class HeaderLint(unittest.TestCase):
    def lint(self, text):
        with tempfile.TemporaryDirectory() as tmp:
            return header.lint(write(tmp, text))

    def test_good_header_passes(self):
        self.assertEqual(self.lint(GOOD), [])

    def test_untagged_pointer_fails(self):
        p = self.lint(GOOD.replace(r"\qc{4} the result", "the result"))
        self.assertTrue(any("out" in x and "without a \\qc" in x for x in p), p)

    def test_wrong_shape_fails(self):
        p = self.lint(GOOD.replace(r"\qc{4} the result", r"\qc{3x3} the result"))
        self.assertTrue(any("declared [4]" in x for x in p), p)

    def test_integer_without_enum_fails(self):
        p = self.lint(GOOD.replace(r"\qc{enum:QC_MODE_*} the mode", "the mode"))
        self.assertTrue(any("enum" in x for x in p), p)

    def test_unknown_enum_fails(self):
        p = self.lint(GOOD.replace("QC_MODE_*", "QC_NOPE_*"))
        self.assertTrue(any("matches no macro" in x for x in p), p)

    def test_missing_param_and_retval_fail(self):
        text = GOOD.replace(" * \\param[in]  mode \\qc{enum:QC_MODE_*} the mode\n", "")
        text = text.replace(" * \\retval ::QC_OK               success\n", "")
        p = self.lint(text)
        self.assertTrue(any("mode has no \\param" in x for x in p), p)
        self.assertTrue(any("no \\retval ::QC_OK" in x for x in p), p)

    def test_wrong_direction_fails(self):
        p = self.lint(GOOD.replace(r"\param[out] out", r"\param[in] out"))
        self.assertTrue(any("an output" in x for x in p), p)

    def test_marker_and_undocumented_macro_fail(self):
        p = self.lint(GOOD + "/* " + "@" * 2 + "SECTION:X" + "@" * 2 + " */\n#define QC_X 1\n")
        self.assertTrue(any("marker" in x for x in p), p)
        self.assertTrue(any("QC_X: a macro without documentation" in x for x in p), p)


class ApiTable(unittest.TestCase):
    def test_untagged_pointer_is_unclassified(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = write(tmp, GOOD.replace(r"\qc{4} the result", "the result"))
            out = os.path.join(tmp, "t.c")
            api_table.main(["api_table", path, out])
            text = open(out, encoding="utf-8").read()
        unclassified = text.split("qa_unclassified[] = {")[1].split("NULL};")[0]
        self.assertIn("qc_demo", unclassified)

    def test_roles_from_tags(self):
        with tempfile.TemporaryDirectory() as tmp:
            h = header.read_all(write(tmp, GOOD))
        f = h.functions[0]
        roles, errors, cp = api_table.classify(f, {f.name: f}, h.constants, set(), set())
        self.assertEqual([r.role for r in roles], ["QA_IN", "QA_INT_IN", "QA_OUT"])
        self.assertTrue(roles[0].unit and not roles[2].unit)
        self.assertEqual(roles[1].ints, [0, 1])
        self.assertEqual(errors, {"QC_ERR_NULL_POINTER"})


class Tags(unittest.TestCase):
    def test_parse_and_render(self):
        t = tags.Tag("n*4,unit")
        self.assertEqual((t.count, t.dims, t.size), ("n", (4,), 4))
        self.assertEqual(tags.render(t), "[n x 4; unit quaternions]")
        self.assertEqual(tags.render(tags.Tag("3x3,opt")),
                         "[3x3 row-major; optional: NULL when not wanted]")
        consts = [("QC_FRAME_BODY", 0), ("QC_FRAME_WORLD", 1)]
        self.assertEqual(tags.render(tags.Tag("enum:QC_FRAME_*"), consts, link=False),
                         "[one of QC_FRAME_BODY, QC_FRAME_WORLD]")

    def test_bad_tags_raise(self):
        for bad in ("4,frobnicate", "4,3", "open", "range:2:1", "enum:lower"):
            with self.assertRaises(tags.TagError, msg=bad):
                tags.Tag(bad)


class RefCheck(unittest.TestCase):
    def test_internal_references_are_caught(self):
        for text in ("see " + "MATH" + ".md", "(" + "iss" + "ue 5)", "the " + "clos" + "ing note",
                     "../" + "shared/x", "@" * 2 + "SECTION"):
            self.assertTrue(any(p.search(text) for p, _ in refcheck.INTERNAL), text)
        self.assertFalse(any(p.search("docs/math.md, tissue") for p, _ in refcheck.INTERNAL))

    def test_timings_in_comments_are_caught(self):
        c = refcheck.comments("int x; /* takes 1.28 ns per call */\nprintf(\"%d ns\");\n", "c")
        self.assertEqual(len(c), 1)
        self.assertTrue(refcheck.TIMING.search(c[0][1]))
        self.assertFalse(refcheck.TIMING.search("eps 1e-9, 3 units, 10^7 steps"))

    def test_dead_links_are_caught(self):
        with tempfile.TemporaryDirectory() as tmp:
            os.makedirs(os.path.join(tmp, "docs"))
            os.makedirs(os.path.join(tmp, "include"))
            write(tmp, "# P {#p}\n[ok](p.md) [dead](nope.md) `tests/none.c` \\ref p \\ref q\n",
                  os.path.join("docs", "p.md"))
            root = refcheck.ROOT
            refcheck.ROOT = tmp
            try:
                problems = []
                refcheck.check_links(problems)
            finally:
                refcheck.ROOT = root
        self.assertEqual(len(problems), 3, problems)


class Layout(unittest.TestCase):
    """An area lacking a home, a capi file without a group, or a function outside its area's
    capi file fails."""

    def tree(self, tmp, drop=(), extra=None, where="demo"):
        files = {
            "include/quatcalc.h": GOOD,
            "src/capi/%s_api.cpp" % where: "QC_API qc_status qc_demo(const double q[4], int32_t m,\n"
                                             "                        double out[4]) {}\n",
            "src/core/demo.hpp": "",
            "tests/demo/CMakeLists.txt": "",
            "docs/demo.md": "",
        }
        files.update(extra or {})
        for name, text in files.items():
            if name in drop:
                continue
            os.makedirs(os.path.join(tmp, os.path.dirname(name)), exist_ok=True)
            write(tmp, text, name)
        return layout.check(tmp)[0]

    def test_complete_area_passes(self):
        with tempfile.TemporaryDirectory() as tmp:
            self.assertEqual(self.tree(tmp), [])

    def test_missing_home_fails(self):
        for home in ("docs/demo.md", "tests/demo/CMakeLists.txt", "src/core/demo.hpp"):
            with tempfile.TemporaryDirectory() as tmp:
                p = self.tree(tmp, drop=(home,))
                self.assertTrue(any(home.split("/")[0] in x for x in p), (home, p))

    def test_capi_file_without_group_fails(self):
        with tempfile.TemporaryDirectory() as tmp:
            p = self.tree(tmp, extra={"src/capi/stray_api.cpp": ""})
            self.assertTrue(any("stray_api.cpp: no header group" in x for x in p), p)

    def test_function_outside_its_area_fails(self):
        with tempfile.TemporaryDirectory() as tmp:
            p = self.tree(tmp, where="other", extra={"src/capi/demo_api.cpp": ""})
            self.assertTrue(any("qc_demo" in x and "other_api.cpp" in x for x in p), p)

    def test_macro_defined_entry_points_count(self):
        text = ("#define QC_J(fname) \\\n    QC_API qc_status qc_jacobian_##fname(void) { return 0; } \\\n"
                "    QC_API qc_status qc_##fname##_j(void) { return 0; }\nQC_J(demo)\n")
        with tempfile.TemporaryDirectory() as tmp:
            path = write(tmp, text, "m_api.cpp")
            self.assertEqual(layout.defined_in(path), {"qc_jacobian_demo", "qc_demo_j"})


if __name__ == "__main__":
    warnings.simplefilter("ignore", ResourceWarning)  # the tools read files with open().read()
    unittest.main(verbosity=1)
