#!/usr/bin/env python3
"""Prints what failed in a ctest run, from its log: each failed test's name
and the reports of its failures (unittest's FAIL/ERROR blocks, GoogleTest's
failure lines, sanitizer reports), so that the end of a long CI log says why.

Usage: failure_digest.py BUILD_DIR
"""
import os
import re
import sys

REPORT_START = re.compile(r"^(FAIL|ERROR): |: Failure$|^==\d+==ERROR: |runtime error: |^Traceback ")
REPORT_END = re.compile(r"^(-{20,}|={20,})$|^\[  FAILED  \]|^\[       OK \]|^\[ RUN      \]")
MAX_LINES_PER_REPORT = 40
MAX_LINES = 400


def failed_tests(build_dir):
    path = os.path.join(build_dir, "Testing", "Temporary", "LastTestsFailed.log")
    if not os.path.exists(path):
        return []
    with open(path, errors="replace") as f:
        return [line.strip().split(":", 1)[1] for line in f if ":" in line]


def test_outputs(build_dir):
    """{test name: its output lines} from ctest's LastTest.log."""
    path = os.path.join(build_dir, "Testing", "Temporary", "LastTest.log")
    outputs, name, lines = {}, None, []
    with open(path, errors="replace") as f:
        for line in f:
            line = line.rstrip("\n")
            m = re.match(r'^\d+/\d+ Testing: (.+)$', line)
            if m:
                name, lines = m.group(1).split("  #")[0], []  # gtest adds "  # GetParam() = ..." 
                outputs[name] = lines
            elif name and line == "<end of output>":
                name = None
            elif name:
                lines.append(line)
    return outputs


def reports(lines):
    """The failure reports in one test's output."""
    out, taking = [], 0
    for line in lines:
        if REPORT_START.search(line):
            if not taking:
                out.append("")
            taking = MAX_LINES_PER_REPORT
        elif taking and REPORT_END.match(line):
            taking = 0
            continue
        if taking:
            out.append(line)
            taking -= 1
    return out


def main():
    build_dir = sys.argv[1]
    failed = failed_tests(build_dir)
    if not failed:
        return
    outputs = test_outputs(build_dir)
    printed = ["", "What failed in " + build_dir + " (from its LastTest.log):"]
    for name in failed:
        printed.append("== " + name)
        printed.extend(reports(outputs.get(name, [])) or ["  (no failure report in its output)"])
    print("\n".join(printed[:MAX_LINES]))


if __name__ == "__main__":
    main()
