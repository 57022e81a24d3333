"""Every ctest name is short, stable and readable.

gtest's value-parameterised tests used to reach ctest as
"Suite/Test/name  # GetParam() = 80-byte object <A0-EB 2E-10 ...>": heap addresses that
change from build to build, in names 600 characters wide. Each suite now has a name
generator and the discovery drops the value (NO_PRETTY_VALUES); this test keeps it so.

Usage: check_test_names.py CTEST BUILD_DIR
"""

import re
import subprocess
import sys

MAX_LEN = 120
ALLOWED = re.compile(r"^[A-Za-z0-9_./:+-]+$")


def main() -> int:
    ctest, build = sys.argv[1], sys.argv[2]
    listing = subprocess.run([ctest, "-N", "--test-dir", build], check=True,
                             capture_output=True, text=True).stdout
    names = [m.group(1) for m in re.finditer(r"^\s*Test\s+#\d+: (.*)$", listing, re.M)]
    if len(names) < 100:
        print(f"only {len(names)} tests listed: is {build} a configured build tree?")
        return 1
    bad = [n for n in names if len(n) > MAX_LEN or not ALLOWED.match(n)]
    for n in bad[:20]:
        print(f"bad test name ({len(n)} characters): {n[:200]}")
    if bad:
        print(f"{len(bad)} of {len(names)} test names are longer than {MAX_LEN} characters "
              "or hold characters other than letters, digits and _./:+-")
        return 1
    print(f"{len(names)} test names, all at most {MAX_LEN} characters of [A-Za-z0-9_./:+-]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
