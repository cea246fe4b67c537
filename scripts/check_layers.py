#!/usr/bin/env python3
"""Checks the layering of the modules (ARCHITECTURE.md, "Modules and the direction of
dependencies") from the build's own declarations:

  - every src/ module is a `manifold_module(NAME SOURCES ... DEPS ...)` in a CMakeLists.txt;
  - a file of module M may include only headers of M and of the modules M declares in DEPS;
  - app/ may include only the modules its target links;
  - a test or benchmark may include only the modules its target links (or what they link);
  - the module graph has no cycle;
  - the station (the missions) never reaches the truth: not evaluation, not the simulator.

Prints every violation with file and line and exits 1 when there is any; exits 0 and prints a
one-line summary otherwise. Usage: scripts/check_layers.py [ROOT]
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
# Modules the station must not reach, directly or through others.
FORBIDDEN_FOR = {"station": {"evaluation", "sim", "sim_truth", "sim_server"}}

CALL_RE = re.compile(r"\b(manifold_module|manifold_test|manifold_benchmark)\s*\(([^)]*)\)", re.S)
INCLUDE_RE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def strip_comments(text):
    return "\n".join(line.split("#", 1)[0] for line in text.splitlines())


def parse_call(body):
    """NAME SOURCES a b DEPS c d -> (name, sources, deps)."""
    words = body.split()
    name, sources, deps, section = words[0], [], [], None
    for w in words[1:]:
        if w in ("SOURCES", "DEPS"):
            section = w
        elif section == "SOURCES":
            sources.append(w)
        elif section == "DEPS":
            deps.append(w)
    return name, sources, deps


def cmake_calls(folder):
    path = os.path.join(folder, "CMakeLists.txt")
    if not os.path.exists(path):
        return []
    text = strip_comments(open(path, encoding="utf-8").read())
    return [(kind, *parse_call(body)) for kind, body in CALL_RE.findall(text)]


def project_deps(deps):
    return {d.split("::", 1)[1] for d in deps if d.startswith("manifold::")}


def main():
    problems = []
    modules = {}  # name -> {"deps": set, "files": [paths]}
    owner = {}    # header or source path (relative to src/) -> module
    for dirpath, _, _ in os.walk(os.path.join(ROOT, "src")):
        for kind, name, sources, deps in cmake_calls(dirpath):
            if kind != "manifold_module":
                continue
            rel_dir = os.path.relpath(dirpath, os.path.join(ROOT, "src"))
            modules[name] = {"deps": project_deps(deps), "dir": rel_dir, "files": []}
            for s in sources:
                stem = os.path.splitext(s)[0]
                for ext in (".cpp", ".h"):
                    rel = os.path.normpath(os.path.join(rel_dir, stem + ext))
                    if os.path.exists(os.path.join(ROOT, "src", rel)):
                        owner[rel] = name
    # Headers and sources without a listed .cpp belong to the module named after their folder
    # (or its last component: src/sim/server -> sim_server is declared there by name).
    primary = {}
    for name, m in modules.items():
        primary.setdefault(m["dir"], name)
        if os.path.basename(m["dir"]) == name or m["dir"].replace(os.sep, "_") == name:
            primary[m["dir"]] = name
    for dirpath, _, files in os.walk(os.path.join(ROOT, "src")):
        rel_dir = os.path.relpath(dirpath, os.path.join(ROOT, "src"))
        for f in files:
            if not f.endswith((".h", ".cpp")):
                continue
            rel = os.path.normpath(os.path.join(rel_dir, f))
            if rel not in owner:
                if rel_dir not in primary:
                    problems.append(f"src/{rel}: in no module (no manifold_module in src/{rel_dir})")
                    continue
                if f.endswith(".cpp"):
                    problems.append(f"src/{rel}: not in the SOURCES of any module (dead file?)")
                owner[rel] = primary[rel_dir]
    for rel, name in owner.items():
        modules[name]["files"].append(rel)

    unknown = {d for m in modules.values() for d in m["deps"] if d not in modules and d != "test_support"}
    for d in sorted(unknown):
        problems.append(f"DEPS names manifold::{d}, which is no module")

    def check_file(path, label, allowed):
        text = open(path, encoding="utf-8", errors="replace").read()
        for m in INCLUDE_RE.finditer(text):
            inc = os.path.normpath(m.group(1))
            if inc not in owner:
                continue  # a local test header, or not a project header
            target = owner[inc]
            if target not in allowed:
                line = text.count("\n", 0, m.start()) + 1
                problems.append(f"{label}:{line}: includes {m.group(1)} of module '{target}', "
                                f"which is not a declared dependency")

    for name, m in modules.items():
        for rel in m["files"]:
            check_file(os.path.join(ROOT, "src", rel), "src/" + rel, {name} | m["deps"])

    # Cycles (depth-first search over DEPS).
    state = {}

    def visit(n, stack):
        state[n] = "open"
        for d in sorted(modules[n]["deps"]):
            if d not in modules:
                continue
            if state.get(d) == "open":
                problems.append("cycle: " + " -> ".join(stack[stack.index(d):] + [d]))
            elif d not in state:
                visit(d, stack + [d])
        state[n] = "done"

    for n in sorted(modules):
        if n not in state:
            visit(n, [n])

    def closure(names):
        seen, todo = set(), list(names)
        while todo:
            n = todo.pop()
            if n in seen or n not in modules:
                continue
            seen.add(n)
            todo.extend(modules[n]["deps"])
        return seen

    for n, forbidden in FORBIDDEN_FOR.items():
        reached = closure(modules.get(n, {}).get("deps", set())) & forbidden
        for f in sorted(reached):
            problems.append(f"module '{n}' reaches '{f}' (the truth / the simulator): not allowed")

    # app: the executable's links.
    app_cmake = strip_comments(open(os.path.join(ROOT, "app", "CMakeLists.txt")).read())
    link = re.search(r"target_link_libraries\(\s*manifold\s+PRIVATE([^)]*)\)", app_cmake, re.S)
    app_allowed = project_deps(link.group(1).split()) if link else set()
    for f in sorted(os.listdir(os.path.join(ROOT, "app"))):
        if f.endswith((".h", ".cpp")):
            check_file(os.path.join(ROOT, "app", f), "app/" + f, app_allowed)

    # Tests and benchmarks: what their target links, transitively.
    checked_tests = 0
    for dirpath, _, _ in os.walk(os.path.join(ROOT, "tests")):
        for kind, name, sources, deps in cmake_calls(dirpath):
            if kind == "manifold_module":
                continue
            allowed = closure(project_deps(deps))
            for s in sources:
                s = s.replace("${PROJECT_SOURCE_DIR}", ROOT)
                path = s if os.path.isabs(s) else os.path.join(dirpath, s)
                if os.path.exists(path):
                    check_file(path, os.path.relpath(path, ROOT), allowed)
                    checked_tests += 1

    if problems:
        print("check_layers: %d problem(s):" % len(problems))
        for p in problems:
            print("  " + p)
        return 1
    edges = sum(len(m["deps"]) for m in modules.values())
    print(f"check_layers: {len(modules)} modules, {edges} declared dependencies, "
          f"{len(owner)} source files and {checked_tests} test files checked: no undeclared "
          f"include, no cycle, the station does not reach the truth")
    return 0


if __name__ == "__main__":
    sys.exit(main())
