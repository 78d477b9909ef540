#!/usr/bin/env python3
"""The stage check bites: deliberate violations in small fixture trees fail it (CTest stage_order_checker)."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_stages  # noqa: E402

DOC = """# Stages
<!-- stage-order: parsed -->
1. `low`: the lower stage.
2. `high`: the higher stage.
<!-- end stage-order -->
"""


class Tree:
    """A fixture tree: ROOT/docs/architecture.md and files under include/ and src/."""

    def __init__(self, files, doc=DOC):
        self.dir = tempfile.TemporaryDirectory()
        self.root = self.dir.name
        self.write("docs/architecture.md", doc)
        for path, text in files.items():
            self.write(path, text)

    def write(self, path, text):
        full = os.path.join(self.root, path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "w", encoding="utf-8") as f:
            f.write(text)

    def check(self):
        return check_stages.check(self.root, os.path.join(self.root, "docs", "architecture.md"))

    def main(self):
        return check_stages.main(["check_stages.py", self.root])


CLEAN = {
    "include/teleomap/low/a.hpp": "#pragma once\n#include <vector>\n",
    "include/teleomap/high/b.hpp": '#pragma once\n#include "teleomap/low/a.hpp"\n',
    "src/teleomap/low/a.cpp": '#include "teleomap/low/a.hpp"\n#include "private.hpp"\n',
    "src/teleomap/low/private.hpp": "#pragma once\n",
    "src/teleomap/high/b.cpp": '#include "teleomap/high/b.hpp"\n#include "../low/private.hpp"\n',
}


class CheckStages(unittest.TestCase):
    def test_a_tree_that_keeps_the_order_passes(self):
        t = Tree(CLEAN)
        self.assertEqual(t.check(), [])
        self.assertEqual(t.main(), 0)

    def test_a_public_header_including_a_higher_stage_fails_naming_file_and_line(self):
        t = Tree({**CLEAN, "include/teleomap/low/a.hpp": '#pragma once\n\n#include "teleomap/high/b.hpp"\n'})
        problems = t.check()
        self.assertEqual(len(problems), 1, problems)
        self.assertTrue(problems[0].startswith(os.path.join("include", "teleomap", "low", "a.hpp") + ":3:"), problems)
        self.assertIn("higher stage 'high'", problems[0])
        self.assertEqual(t.main(), 1)

    def test_a_relative_include_into_a_higher_stage_fails(self):
        t = Tree({**CLEAN, "src/teleomap/high/private.hpp": "#pragma once\n",
                  "src/teleomap/low/a.cpp": '#include "teleomap/low/a.hpp"\n#include "../high/private.hpp"\n'})
        problems = t.check()
        self.assertEqual(len(problems), 1, problems)
        self.assertIn("a.cpp:2:", problems[0])
        self.assertIn("'high'", problems[0])

    def test_an_angle_bracket_include_counts_too(self):
        t = Tree({**CLEAN, "src/teleomap/low/a.cpp": "#include <teleomap/high/b.hpp>\n"})
        self.assertEqual(len(t.check()), 1)

    def test_a_stage_folder_the_doc_does_not_list_fails(self):
        t = Tree({**CLEAN, "include/teleomap/extra/c.hpp": "#pragma once\n"})
        problems = t.check()
        self.assertEqual(len(problems), 1, problems)
        self.assertIn("'extra' is not in the stage order", problems[0])

    def test_a_listed_stage_without_a_folder_fails(self):
        doc = DOC.replace("2. `high`", "2. `middle`: gone.\n3. `high`")
        problems = Tree(CLEAN, doc).check()
        self.assertEqual(len(problems), 1, problems)
        self.assertIn("'middle' has no folder", problems[0])

    def test_the_order_is_read_from_the_doc(self):
        # The same tree against the reversed order: now low's includes of nothing pass, and high's
        # include of low is the violation.
        doc = DOC.replace("1. `low`: the lower stage.\n2. `high`: the higher stage.",
                          "1. `high`: now lowest.\n2. `low`: now highest.")
        problems = Tree(CLEAN, doc).check()
        self.assertEqual(len(problems), 2, problems)  # b.hpp -> low/a.hpp, b.cpp -> ../low/private.hpp
        self.assertTrue(all("higher stage 'low'" in p for p in problems), problems)

    def test_a_doc_without_the_markers_is_an_error(self):
        t = Tree(CLEAN, "# Stages\n1. `low`\n2. `high`\n")
        with self.assertRaises(check_stages.CheckError):
            t.check()
        self.assertEqual(t.main(), 2)

    def test_a_stage_listed_twice_is_an_error(self):
        with self.assertRaises(check_stages.CheckError):
            Tree(CLEAN, DOC.replace("2. `high`", "2. `low`: again.\n3. `high`")).check()


if __name__ == "__main__":
    unittest.main(verbosity=2)
