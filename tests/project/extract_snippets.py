#!/usr/bin/env python3
"""Turn the ```cpp blocks of Markdown pages into C++ sources, so that the docs compile.

Usage: extract_snippets.py --root SRC --output-dir DIR PAGE.md...

The fence's info string says how a block is built (only its first word, cpp, is the
language, so every variant renders as C++):

  ```cpp            statements: the plain blocks of one page form one function body, in order,
                    so a page's later blocks build on its earlier ones; the function runs
  ```cpp global     declarations at namespace scope (functions, types) ahead of that body
  ```cpp nocompile  not compiled: a fragment that cannot stand alone (use sparingly)
  ```cpp WORD       also needs WORD (e.g. ceres): built as its own unit, only when CMake finds
                    that requirement (tests/project/CMakeLists.txt maps the words)

A block that defines `int main(` is a whole program: its own executable, run as a test.
`#include` lines are hoisted to the top of the generated file. `#line` directives point every
diagnostic at the Markdown file and line.

Writes DIR/<unit>.cpp (unchanged files are left alone, so nothing rebuilds needlessly) and
DIR/snippets.cmake, one rigid_docs_snippet(<unit> <source> <requirements...>) call per unit.
"""

import argparse
import os
import re
import sys

FENCE_OPEN = re.compile(r"^(?P<indent>\s*)```cpp(?P<info>[^`]*)$")
FENCE_CLOSE = re.compile(r"^\s*```\s*$")
INCLUDE = re.compile(r"^\s*#\s*include\s*[<\"]")
MAIN = re.compile(r"\bint\s+main\s*\(")
KNOWN_WORDS = {"global", "nocompile"}


class Block:
    def __init__(self, page, line, words, text):
        self.page = page  # path relative to the source root
        self.line = line  # 1-based line of the first code line
        self.words = words
        self.text = text  # list of lines, indentation of the fence removed


def parse(path, rel):
    blocks = []
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        m = FENCE_OPEN.match(lines[i])
        if not m:
            i += 1
            continue
        indent = len(m.group("indent"))
        words = m.group("info").split()
        start = i + 1
        j = start
        while j < len(lines) and not FENCE_CLOSE.match(lines[j]):
            j += 1
        if j == len(lines):
            sys.exit(f"{rel}:{i + 1}: ```cpp block without a closing fence")
        body = [ln[indent:] if ln[:indent].strip() == "" else ln for ln in lines[start:j]]
        blocks.append(Block(rel, start + 1, words, body))
        i = j + 1
    return blocks


def identifier(rel):
    name = re.sub(r"\.md$", "", rel)
    return re.sub(r"[^A-Za-z0-9]", "_", name).lower()


def line_directive(block, path):
    return f'#line {block.line} "{path}"'


def split_includes(block):
    """The block's #include lines, and its text with each of them blanked (lines keep)."""
    includes, text = [], []
    for ln in block.text:
        if INCLUDE.match(ln):
            includes.append(ln.strip())
            text.append("")
        else:
            text.append(ln)
    return includes, text


def unit_source(pages, root, header):
    """One translation unit: every page's global blocks and statement function, and a main
    that runs the pages in order. pages: list of (rel, [blocks])."""
    includes, parts, calls = [], [], []
    for rel, blocks in pages:
        ns = identifier(rel)
        path = os.path.join(root, rel)
        globals_, statements = [], []
        for b in blocks:
            inc, text = split_includes(b)
            includes += [x for x in inc if x not in includes]
            (globals_ if "global" in b.words else statements).append((b, text))
        parts.append(f"namespace rigid_docs::{ns} {{")
        for b, text in globals_:
            parts += [line_directive(b, path)] + text
        parts.append("void run() {")
        for b, text in statements:
            parts += [line_directive(b, path)] + text
        parts += ["}", f"}}  // namespace rigid_docs::{ns}", ""]
        calls.append(f"  rigid_docs::{ns}::run();")
    out = [header] + includes + [""] + parts
    out += ["int main() {"] + calls + ["  return 0;", "}", ""]
    return "\n".join(out)


def program_source(block, root, header):
    includes, text = split_includes(block)
    path = os.path.join(root, block.page)
    return "\n".join([header] + includes + [line_directive(block, path)] + text + [""])


def write_if_changed(path, text):
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    except FileNotFoundError:
        pass
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", required=True, help="source root; pages are named relative to it")
    ap.add_argument("--output-dir", required=True)
    ap.add_argument("pages", nargs="+")
    args = ap.parse_args()
    root = os.path.abspath(args.root)
    os.makedirs(args.output_dir, exist_ok=True)

    # units: name -> (source text, requirements)
    units = {}
    grouped = {}  # requirement tuple -> [(rel, [blocks])]
    count = 0
    for page in args.pages:
        rel = os.path.relpath(os.path.abspath(page), root)
        header = "// Generated by tests/project/extract_snippets.py from the docs: do not edit."
        per_req = {}
        for b in parse(page, rel):
            if "nocompile" in b.words:
                continue
            count += 1
            reqs = tuple(sorted(w for w in b.words if w not in KNOWN_WORDS))
            if any(MAIN.search(ln) for ln in b.text):
                name = f"{identifier(rel)}_line{b.line}"
                units[name] = (program_source(b, root, header), reqs)
            else:
                per_req.setdefault(reqs, []).append(b)
        for reqs, blocks in per_req.items():
            grouped.setdefault(reqs, []).append((rel, blocks))
    for reqs, pages in grouped.items():
        name = "docs" + "".join("_" + r for r in reqs)
        header = "// Generated by tests/project/extract_snippets.py from the docs: do not edit."
        units[name] = (unit_source(pages, root, header), reqs)

    cmake = ["# Generated by tests/project/extract_snippets.py: do not edit."]
    for name, (text, reqs) in sorted(units.items()):
        source = os.path.join(os.path.abspath(args.output_dir), name + ".cpp")
        write_if_changed(source, text)
        call = " ".join([name, '"' + source + '"', *reqs])
        cmake.append(f"rigid_docs_snippet({call})")
    cmake.append(f"set(RIGID_DOCS_BLOCKS {count})")
    write_if_changed(os.path.join(args.output_dir, "snippets.cmake"), "\n".join(cmake) + "\n")


if __name__ == "__main__":
    main()
