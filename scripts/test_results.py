#!/usr/bin/python3
"""Counts the JUnit results that catkin's run_tests wrote, test case by test
case (catkin_test_results counts gtest files twice), prints each failure and
the closing line "N passed, N failed, N skipped". Exits 1 on any failure or
when no result exists."""
import pathlib
import sys
import xml.etree.ElementTree as ET

MAX_DETAIL_LINES = 8  # of each failure's message, so that a CI excerpt says why


def main(folder):
    passed, failed, skipped = 0, [], 0
    files = sorted(pathlib.Path(folder).rglob("*.xml"))
    for f in files:
        try:
            root = ET.parse(f).getroot()
        except ET.ParseError as e:
            failed.append(f"{f.name}: unreadable result ({e})")
            continue
        cases = list(root.iter("testcase"))
        if not cases and root.get("errors", "0") != "0":
            failed.append(f"{f.name}: {root.get('name', '?')} produced no test case")
        for case in cases:
            name = f"{f.stem}: {case.get('classname', '')}.{case.get('name', '')}"
            problems = case.findall("failure") + case.findall("error")
            if problems:
                # gtest's first line is file:line; the reason follows it.
                text = problems[0].text or problems[0].get("message") or ""
                detail = [l.strip() for l in text.strip().splitlines() if l.strip()][:MAX_DETAIL_LINES]
                failed.append(name + (" -- " + "\n    ".join(detail) if detail else ""))
            elif case.findall("skipped") or case.get("status") == "notrun":
                skipped += 1
            else:
                passed += 1
    for line in failed:
        print("FAILED", line)
    print(f"{len(files)} result files")
    if not files:
        print("no test results found")
        failed.append("no results")
    print(f"{passed} passed, {len(failed)} failed, {skipped} skipped")
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
