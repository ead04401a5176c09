"""Print again what made a book build fail: ``python book/tools/problems.py LOG``.

``make book`` keeps the build's output in ``_build/book.log``. A CI log
often shows only its last lines, where Sphinx says no more than "build
finished with problems, 1 warning". This prints, at the end, every warning
and error line of the log and, for a notebook that failed to execute, the
last lines of the traceback that myst-nb saved in a report file.
"""

import re
import sys
from pathlib import Path

ANSI = re.compile(r"\x1b\[[0-9;]*m")
PROBLEM = re.compile(r"\b(WARNING|ERROR|CRITICAL)\b")
TRACEBACK_FILE = re.compile(r"traceback saved in:?\s*(\S+)")
TRACEBACK_LINES = 40


def problems(log_text):
    """The warning and error lines of a build log, and the report files named."""
    lines = [ANSI.sub("", line) for line in log_text.splitlines()]
    found = [line for line in lines if PROBLEM.search(line)]
    reports = [m.group(1) for line in found if (m := TRACEBACK_FILE.search(line))]
    return found, reports


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: python book/tools/problems.py _build/book.log")
    found, reports = problems(Path(argv[1]).read_text(errors="replace"))
    print(f"\n==== the book build failed: {len(found)} warning or error line(s) ====")
    for line in found:
        print(line)
    for report in reports:
        path = Path(report)
        print(f"\n---- last lines of {path} ----")
        if path.is_file():
            print("\n".join(path.read_text(errors="replace").splitlines()[-TRACEBACK_LINES:]))
        else:
            print("(the file is missing)")
    print("==== end of the build's problems ====")


if __name__ == "__main__":
    main(sys.argv)
