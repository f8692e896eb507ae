#!/usr/bin/env python3
"""Checks the unity batches of a configured build (GAZELIGHT_UNITY_TESTS) for file-scope names
that two sources of one batch both declare: a redefinition error at best, at worst an overload
that silently changes which function a call picks. Repeating the same using-declaration is fine.
Usage: tools/unity-clash-check.py BUILD_DIR. Exit 1 with the clashes listed, 2 without batches."""
import collections
import glob
import os
import re
import sys

DECLARATIONS = [
    re.compile(r"^(?:static |inline |constexpr |const |template <[^>]*> )*[\w:<>,\*&\s]+?[\s\*&](\w+)\s*\("),
    re.compile(r"^(?:struct|class|enum class|enum|union) (\w+)"),
    re.compile(r"^(?:static |inline )*(?:constexpr|const) [\w:<>,\s\*&]+?\b(\w+)\s*(?:=|\{|\[)"),
    re.compile(r"^namespace (\w+) ="),
    re.compile(r"^#define (\w+)"),
]
USING = re.compile(r"^using (?:[\w:]+::)?(\w+)\s*[;=]")
GTEST_MACROS = {"TEST", "TEST_F", "TEST_P", "TYPED_TEST", "INSTANTIATE_TEST_SUITE_P", "main"}


def file_scope_names(path):
    """(name, how) pairs declared at column 0; `how` is the using-declaration's text, else None."""
    with open(path, errors="replace") as source:
        for line in source:
            if line.startswith((" ", "\t", "//", "}", "#include", "return")):
                continue
            using = USING.match(line)
            if using:
                yield using.group(1), line.strip()
                continue
            for pattern in DECLARATIONS:
                match = pattern.match(line)
                if match and match.group(1) not in GTEST_MACROS:
                    yield match.group(1), None
                    break


def main():
    build_dir = sys.argv[1] if len(sys.argv) > 1 else "build/release"
    batches = sorted(glob.glob(f"{build_dir}/**/Unity/unity_*_cxx.cxx", recursive=True))
    if not batches:
        print(f"{build_dir}: no unity batches (configure it with GAZELIGHT_UNITY_TESTS=ON)", file=sys.stderr)
        return 2
    clashes = 0
    stale = 0
    for batch in batches:
        with open(batch) as text:
            sources = re.findall(r'#include "([^"]+)"', text.read())
        # A batch of a target that moved or was removed stays in an existing build directory (CMake
        # does not delete it); its sources are gone, and it is no longer compiled.
        if not all(os.path.exists(source) for source in sources):
            stale += 1
            continue
        declared = collections.defaultdict(dict)  # name -> {source: how}
        for source in sources:
            for name, how in file_scope_names(source):
                declared[name][source] = how
        for name, where in sorted(declared.items()):
            hows = set(where.values())
            if len(where) > 1 and not (len(hows) == 1 and None not in hows):
                clashes += 1
                print(f"{batch}: {name} in {', '.join(sorted(where))}")
    stale_note = f" ({stale} stale ones of removed targets skipped)" if stale else ""
    print(f"unity batches: {len(batches) - stale} checked{stale_note}, {clashes} shared file-scope names")
    return 1 if clashes else 0


if __name__ == "__main__":
    sys.exit(main())
