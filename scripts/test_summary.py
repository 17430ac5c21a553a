#!/usr/bin/python3
"""Totals over every JUnit XML catkin wrote; exits non-zero on any failure,
on zero tests, or when a test did not run (catkin writes MISSING-*.xml then).
Each failed case is followed by the last lines of its failure text."""
import glob
import os
import sys
import xml.etree.ElementTree as ET

MESSAGE_LINES = 8


def failure_lines(element, n=MESSAGE_LINES):
    """The last n non-empty lines of a failure's text (the assertion and its values), or its
    message attribute: CI shows only the end of the output, so the reason must be here."""
    text = (element.text or "").strip() or element.get("message", "")
    lines = [line.rstrip() for line in text.splitlines() if line.strip()]
    return [line[:300] for line in lines[-n:]]


def main():
    results_dir, run_rc = sys.argv[1], int(sys.argv[2])
    passed = failed = skipped = 0
    problems = []
    files = sorted(glob.glob(os.path.join(results_dir, "**", "*.xml"), recursive=True))
    for path in files:
        name = os.path.relpath(path, results_dir)
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as exc:
            problems.append(f"{name}: unreadable result ({exc})")
            failed += 1
            continue
        # rostest-*.xml only says whether the launched test produced results; its
        # test cases are counted from their own rosunit-*.xml, so count the
        # wrapper only when it failed.
        wrapper = os.path.basename(path).startswith("rostest-")
        suites = [root] if root.tag == "testsuite" else root.findall("testsuite")
        if root.tag == "testsuites" and not suites:
            suites = [root]
        for suite in suites:
            for case in suite.iter("testcase"):
                bad = case.find("failure")
                if bad is None:
                    bad = case.find("error")
                if bad is not None:
                    failed += 1
                    problems.append(f"{name}: {case.get('classname', '')}.{case.get('name', '')} FAILED")
                    problems.extend("    " + line for line in failure_lines(bad))
                elif wrapper:
                    continue
                elif case.find("skipped") is not None:
                    skipped += 1
                else:
                    passed += 1
        if os.path.basename(path).startswith("MISSING"):
            problems.append(f"{name}: test did not produce results (crashed or did not run)")
    for p in problems:
        print(p)
    if not files or passed + failed == 0:
        print("no test results found: no test ran")
        failed = max(failed, 1)
    if run_rc != 0 and failed == 0:
        print(f"run_tests exited {run_rc} although every result passed: see build/run_tests.log")
        failed = 1
    tail = f", {skipped} skipped" if skipped else ""
    print(f"{passed} passed, {failed} failed{tail}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
