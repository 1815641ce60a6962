#!/usr/bin/env python3
"""Friend functions of the public headers without a doc comment.

Usage: check_friends.py HEADER...

Doxygen lists a friend function defined in its class (a hidden friend such as operator<<) on
the class's page, but does not warn when it has no comment, so WARN_IF_UNDOCUMENTED misses it.
This check fills that gap for the docs target: every `friend` declaration other than a friend
class has a `///` comment on the lines before it (above any `template <...>` line), or stands
in a `///@{ ... ///@}` member group, whose comment covers it. Exits 1 with one line per miss.
"""

import re
import sys

FRIEND = re.compile(r"^\s*friend\s+(?!(class|struct)\b)")
TEMPLATE = re.compile(r"^\s*template\s*<")


def misses(path):
    lines = open(path, encoding="utf-8").read().split("\n")
    in_group = False
    for n, line in enumerate(lines):
        s = line.strip()
        if s.startswith("///@{"):
            in_group = True
        elif s.startswith("///@}"):
            in_group = False
        if not FRIEND.match(line) or in_group:
            continue
        k = n - 1
        while k >= 0 and TEMPLATE.match(lines[k]):
            k -= 1
        if k < 0 or not lines[k].strip().startswith("///"):
            yield n + 1, s


def main():
    problems = [f"{p}:{n}: friend function without a /// comment: {s}"
                for p in sys.argv[1:] for n, s in misses(p)]
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
