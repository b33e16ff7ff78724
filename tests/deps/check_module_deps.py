#!/usr/bin/env python3
"""The module include DAG: no module of lib/ includes a module above it.

The modules and their order come from lib/CMakeLists.txt (`foreach(module ...)`), and
each module's dependencies from the DEPS of its myospace_module() call in
lib/<module>/CMakeLists.txt. A module may include its own headers and those of the
modules it depends on, directly or transitively; every other `#include "<module>/..."` (or `<module/...>`)
in lib/<module>/ (headers and sources) is a forbidden edge, reported as
  lib/io/foo.cpp:12: #include "sim/simulation.h": io may not include sim (io depends on: common, model, muscle)
Also refused: a DEPS entry naming a module that comes later in the module order (or is
unknown), a cycle, and an include of tools/ or python/ from lib/.

Usage: check_module_deps.py [REPOSITORY_ROOT]   (default: two levels above this file)
Exit status 0 when the DAG holds, 1 with one line per violation on stderr.
"""
import os
import re
import sys

DEPS_ENTRY = re.compile(r"^myospace_(\w+)$")
INCLUDE = re.compile(r'^\s*#\s*include\s*["<]([A-Za-z0-9_]+)/[^">]*[">]')
# directories above every module: lib/ must never include them (the CLI, the Python
# module, and the validation suite, validation/src/validate, which is not part of the engine)
ABOVE_ALL = ("tools", "python", "validate")


def strip_comments(cmake_text):
    return "\n".join(line.split("#", 1)[0] for line in cmake_text.splitlines())


def read_module_order(lib_dir):
    path = os.path.join(lib_dir, "CMakeLists.txt")
    text = strip_comments(open(path, encoding="utf-8").read())
    m = re.search(r"foreach\s*\(\s*module\s+([^)]*)\)", text)
    if not m:
        raise SystemExit(f"{path}: no foreach(module ...) listing the modules")
    return m.group(1).split()


def read_deps(lib_dir, module):
    """The myospace_* DEPS of lib/<module>/CMakeLists.txt, with the line of each."""
    path = os.path.join(lib_dir, module, "CMakeLists.txt")
    text = strip_comments(open(path, encoding="utf-8").read())
    m = re.search(r"myospace_module\s*\(\s*" + re.escape(module) + r"\b(.*?)\)", text, re.S)
    if not m:
        raise SystemExit(f"{path}: no myospace_module({module} ...) call")
    words = m.group(1).split()
    if "DEPS" not in words:
        return path, []
    deps = []
    for word in words[words.index("DEPS") + 1:]:
        if word in ("SOURCES",):
            break
        d = DEPS_ENTRY.match(word)
        if d:
            deps.append(d.group(1))
    return path, deps


def closure(module, direct):
    seen, stack = set(), list(direct[module])
    while stack:
        m = stack.pop()
        if m not in seen:
            seen.add(m)
            stack.extend(direct.get(m, []))
    return seen


def check(root):
    lib_dir = os.path.join(root, "lib")
    order = read_module_order(lib_dir)
    rank = {m: i for i, m in enumerate(order)}
    errors = []
    direct = {}
    for module in order:
        path, deps = read_deps(lib_dir, module)
        direct[module] = deps
        for d in deps:
            if d not in rank:
                errors.append(f"{os.path.relpath(path, root)}: {module} DEPS myospace_{d}: no module {d} in lib/CMakeLists.txt")
            elif rank[d] >= rank[module]:
                errors.append(f"{os.path.relpath(path, root)}: {module} DEPS myospace_{d}: {d} comes after {module} "
                              f"in the module order of lib/CMakeLists.txt ({' '.join(order)})")
    allowed = {m: closure(m, direct) for m in order}
    for module in order:
        if module in allowed[module]:
            errors.append(f"lib/{module}/CMakeLists.txt: {module} depends on itself through its DEPS (a cycle)")
    known = set(order)
    for module in order:
        mdir = os.path.join(lib_dir, module)
        sources = sorted(os.path.join(d, n) for d, _, names in os.walk(mdir) for n in names
                         if n.endswith((".h", ".hpp", ".cpp", ".cc", ".c")))
        for path in sources:
            with open(path, encoding="utf-8", errors="replace") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    where = f"{os.path.relpath(path, root)}:{number}: {line.strip()}"
                    if target in ABOVE_ALL:
                        errors.append(f"{where}: {module} may not include {target}/ (above every module)")
                    elif target in known and target != module and target not in allowed[module]:
                        deps = ", ".join(sorted(allowed[module])) or "nothing"
                        errors.append(f"{where}: {module} may not include {target} "
                                      f"(forbidden edge {module} -> {target}; {module} depends on: {deps})")
    return order, direct, errors


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(__file__), "..", ".."))
    order, direct, errors = check(root)
    for e in errors:
        print(e, file=sys.stderr)
    if errors:
        print(f"module include DAG: {len(errors)} violation(s)", file=sys.stderr)
        return 1
    edges = sum(len(v) for v in direct.values())
    print(f"module include DAG holds: {len(order)} modules ({' < '.join(order)}), {edges} direct DEPS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
