#!/usr/bin/python3
"""Keeps docs/model.md's "Equation to code" table true: every file it names exists under src/,
and every function it names is defined or declared in one of that row's files.

    check_model_table.py [REPO]        check REPO's table (default: this script's repository)
    check_model_table.py --self-test   check that a row naming a missing function is reported

Exit 0 when the table is true, 1 with one line per problem otherwise.
"""
import glob
import os
import re
import sys
import tempfile

HEADING = "## Equation to code"
CODE = re.compile(r"`([^`]+)`")


def table_rows(markdown):
    """The cells of each data row of the table under HEADING."""
    section = markdown.split(HEADING, 1)
    if len(section) < 2:
        raise ValueError(f"no '{HEADING}' section")
    rows = []
    for line in section[1].splitlines():
        if line.startswith("## "):
            break
        if not line.startswith("|") or set(line) <= set("|- "):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[:2] == ["equation", "what"]:
            continue
        rows.append(cells)
    return rows


def files_of(src, cell):
    """The files a cell's `path` entries name (`x.*` is every x.<ext>); missing ones separately."""
    found, missing = [], []
    for pattern in CODE.findall(cell):
        matches = sorted(glob.glob(os.path.join(src, pattern)))
        if matches:
            found.extend(matches)
        else:
            missing.append(pattern)
    return found, missing


def functions_of(cell):
    """(class or None, name, qualified) of each `name()` / `Class::name()` of a cell; a bare name
    after a qualified one may belong to the same class, as the table writes `A::f()`, `g()`."""
    names, owner = [], None
    for entry in CODE.findall(cell):
        if not entry.endswith("()"):
            continue
        qualified = entry[:-2].split("::")
        if len(qualified) == 2:
            owner = qualified[0]
            names.append((owner, qualified[1], True))
        else:
            names.append((owner, qualified[0], False))
    return names


def is_in(texts, owner, name):
    call = re.compile(r"\b" + re.escape(name) + r"\s*\(")
    for text in texts:
        if owner is not None and re.search(re.escape(owner) + r"::" + re.escape(name) + r"\s*\(",
                                           text):
            return True
    for text in texts:  # declared inside the class, or a free function
        if owner is not None and not re.search(r"\b(class|struct)\s+" + re.escape(owner) + r"\b",
                                               text):
            continue
        if call.search(text):
            return True
    return False


def check(repo):
    src = os.path.join(repo, "src")
    with open(os.path.join(repo, "docs", "model.md"), encoding="utf-8") as f:
        rows = table_rows(f.read())
    problems = []
    if not rows:
        problems.append("docs/model.md: the equation table has no rows")
    for cells in rows:
        if len(cells) != 4:
            problems.append(f"docs/model.md: row {cells!r}: expected 4 cells")
            continue
        equation, _, file_cell, function_cell = cells
        files, missing = files_of(src, file_cell)
        for pattern in missing:
            problems.append(f"docs/model.md: row '{equation}': no file src/{pattern}")
        texts = []
        for path in files:
            with open(path, encoding="utf-8") as f:
                texts.append(f.read())
        for owner, name, qualified in functions_of(function_cell):
            if not is_in(texts, owner, name) and (qualified or not is_in(texts, None, name)):
                shown = f"{owner}::{name}()" if owner else f"{name}()"
                problems.append(f"docs/model.md: row '{equation}': {shown} is not in {file_cell}")
    return problems


def self_test():
    """A table naming a function its file lacks, and a missing file, must both be reported."""
    with tempfile.TemporaryDirectory() as repo:
        os.makedirs(os.path.join(repo, "src", "model"))
        os.makedirs(os.path.join(repo, "docs"))
        with open(os.path.join(repo, "src", "model", "a.hpp"), "w", encoding="utf-8") as f:
            f.write("double present(int x);\nclass K {\n  void method();\n};\n")
        with open(os.path.join(repo, "docs", "model.md"), "w", encoding="utf-8") as f:
            f.write(f"{HEADING}\n\n| equation | what | file | function |\n|---|---|---|---|\n"
                    "| (1) | ok | `model/a.*` | `present()`, `K::method()` |\n"
                    "| (2) | bad | `model/a.*` | `absent()`, `K::other()` |\n"
                    "| (3) | bad | `model/none.*` | `present()` |\n")
        problems = check(repo)
    expected = ["absent()", "K::other()", "no file src/model/none.*"]
    ok = len(problems) == 4 and all(any(e in p for p in problems) for e in expected)
    print("self-test " + ("passed" if ok else "FAILED: " + repr(problems)))
    return 0 if ok else 1


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    repo = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    problems = check(repo)
    for p in problems:
        print(p)
    if not problems:
        print("docs/model.md: the equation table is true")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
