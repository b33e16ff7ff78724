#!/usr/bin/env python3
"""check_module_deps.py on small made-up trees: it must name the file, line and the
forbidden edge, and refuse a DEPS entry that points up the module order."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

CHECKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_module_deps.py")


def write(root, path, text):
    full = os.path.join(root, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "w", encoding="utf-8") as f:
        f.write(text)


class CheckerTest(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix="myospace_deps_")
        write(self.root, "lib/CMakeLists.txt", "foreach(module base mid top)\n  add_subdirectory(${module})\nendforeach()\n")
        write(self.root, "lib/base/CMakeLists.txt", "myospace_module(base SOURCES b.cpp DEPS Eigen3::Eigen)\n")
        write(self.root, "lib/mid/CMakeLists.txt", "myospace_module(mid SOURCES m.cpp DEPS myospace_base)\n")
        write(self.root, "lib/top/CMakeLists.txt", "# top\nmyospace_module(top\n  SOURCES t.cpp\n  DEPS myospace_mid)\n")
        write(self.root, "lib/base/b.h", "#pragma once\n#include <vector>\n")
        write(self.root, "lib/mid/m.h", '#pragma once\n#include "base/b.h"\n')
        write(self.root, "lib/top/t.cpp", '#include "top/t.h"\n#include "base/b.h"\n')  # transitive: allowed

    def tearDown(self):
        shutil.rmtree(self.root)

    def run_checker(self):
        return subprocess.run([sys.executable, CHECKER, self.root], capture_output=True, text=True)

    def test_clean_tree_passes(self):
        r = self.run_checker()
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("3 modules (base < mid < top)", r.stdout)

    def test_upward_include_is_named(self):
        write(self.root, "lib/base/b.cpp", '#include "base/b.h"\n\n  #include "mid/m.h"\n')
        r = self.run_checker()
        self.assertEqual(r.returncode, 1)
        self.assertIn('lib/base/b.cpp:3: #include "mid/m.h": base may not include mid '
                      "(forbidden edge base -> mid; base depends on: nothing)", r.stderr)

    def test_angle_brackets_and_subdirectories(self):
        write(self.root, "lib/mid/detail/x.h", '#pragma once\n#include <top/t.h>\n')
        r = self.run_checker()
        self.assertEqual(r.returncode, 1)
        self.assertIn("lib/mid/detail/x.h:2: #include <top/t.h>: mid may not include top "
                      "(forbidden edge mid -> top; mid depends on: base)", r.stderr)

    def test_include_of_tools_is_refused(self):
        write(self.root, "lib/top/t.h", '#pragma once\n#include "tools/commands.h"\n')
        r = self.run_checker()
        self.assertEqual(r.returncode, 1)
        self.assertIn('lib/top/t.h:2: #include "tools/commands.h": top may not include tools/', r.stderr)

    def test_deps_up_the_order_is_refused(self):
        write(self.root, "lib/mid/CMakeLists.txt", "myospace_module(mid SOURCES m.cpp DEPS myospace_base myospace_top)\n")
        r = self.run_checker()
        self.assertEqual(r.returncode, 1)
        self.assertIn("lib/mid/CMakeLists.txt: mid DEPS myospace_top: top comes after mid", r.stderr)


if __name__ == "__main__":
    unittest.main()
