#!/usr/bin/env python3
"""Which failed tests of a ctest run may be run again under the sanitizers.

usage: tracer_crashes.py JUNIT.xml

Prints the names of the failed tests whose output carries LeakSanitizer's exit-time tracer
crash ("Tracer caught signal", after every GoogleTest case had passed): a known LSan fault
under load, not ours. Exits 1 when any other test failed (its name on stderr): such a failure
is never retried. Exits 0 otherwise (also when nothing failed).
"""
import re
import sys
import xml.etree.ElementTree as ET

TRACER = re.compile(r"LeakSanitizer has encountered a fatal error|Tracer caught signal")
PASSED = re.compile(r"\[  PASSED  \] \d+ tests?\.")


def main() -> int:
    retry, real = [], []
    for case in ET.parse(sys.argv[1]).getroot().iter("testcase"):
        if case.get("status") not in ("fail", "failed") and case.find("failure") is None:
            continue
        out = "".join(e.text or "" for e in case.iter() if e.tag in ("system-out", "failure"))
        name = case.get("name", "?")
        # Retried only when the tests themselves all passed and the crash came after.
        if TRACER.search(out) and PASSED.search(out) and "[  FAILED  ]" not in out:
            retry.append(name)
        else:
            real.append(name)
    for name in real:
        print(f"failed (not retried): {name}", file=sys.stderr)
    print("\n".join(retry))
    return 1 if real else 0


if __name__ == "__main__":
    sys.exit(main())
