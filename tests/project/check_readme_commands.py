#!/usr/bin/env python3
"""README.md's shell commands against .ci/run, so that a newcomer runs what CI runs.

Usage: check_readme_commands.py README.md .ci/run

- Every command line of the README's ```sh blocks occurs in a non-comment line of .ci/run.
- `sudo apt-get install` lines are checked against .ci/run's `packages=(...)` list instead:
  one of them names exactly that list (the full line), the others a part of it.
- The README's first command is the first build command .ci/run runs (the main job).
Exits 1 with one line per problem.
"""

import re
import sys


def sh_lines(readme):
    lines, inside = [], False
    for ln in readme.split("\n"):
        s = ln.strip()
        if s.startswith("```"):
            inside = (not inside) and s == "```sh"
            continue
        if inside and s and not s.startswith("#"):
            lines.append(s)
    return lines


def runs(cmd, line):
    """cmd occurs in line as a whole command (`preset ci` is not `preset ci-clang`)."""
    return re.search(r"(^|[\s;&|(])" + re.escape(cmd) + r"($|[\s;&|)])", line) is not None


def main():
    readme_path, ci_path = sys.argv[1:3]
    readme = open(readme_path, encoding="utf-8").read()
    ci = open(ci_path, encoding="utf-8").read()
    ci_code = [ln.strip() for ln in ci.split("\n") if ln.strip() and not ln.strip().startswith("#")]
    m = re.search(r"^packages=\(([^)]*)\)", ci, re.M)
    if not m:
        sys.exit(f"{ci_path}: no packages=(...) list")
    packages = set(m.group(1).split())

    problems, apt_exact = [], False
    commands = sh_lines(readme)
    for cmd in commands:
        if cmd.startswith("sudo apt-get install"):
            named = set(cmd.split()[3:])
            if not named <= packages:
                problems.append(f"apt line names {sorted(named - packages)}, not in {ci_path}")
            apt_exact = apt_exact or named == packages
        elif not any(runs(cmd, ln) for ln in ci_code):
            problems.append(f"README command not run by {ci_path}: {cmd}")
    if not apt_exact:
        problems.append(f"no README apt line names exactly {ci_path}'s packages")

    first = next((c for c in commands if c.startswith("cmake")), None)
    ci_first = next((ln for ln in ci_code if re.match(r"cmake --(workflow|preset|build)", ln)), None)
    if first != ci_first:
        problems.append(f"README's first command {first!r}; {ci_path} runs {ci_first!r} first")

    for p in problems:
        print(f"check_readme_commands: {p}")
    if problems:
        return 1
    print(f"check_readme_commands: {len(commands)} README command(s) match {ci_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
