#!/usr/bin/env python3
"""Unity batches for clang-tidy (tools/lint.sh tidy).

clang-tidy spends most of its time parsing and walking the standard, GLM and JSON headers that every
source includes; a batch of up to BATCH sources that compile with the same flags is parsed once, as
the unity builds compile them (docs/performance.md, "CI time"). The members are #included by absolute path, so their diagnostics count as diagnostics in
headers: .clang-tidy's HeaderFilterRegex must match every linted directory.

Usage: tidy-batches.py DATABASE_DIR OUT_DIR SHARD SHARDS FILE...
Reads DATABASE_DIR/compile_commands.json, writes the batch sources of shard SHARD (1-based, of
SHARDS, batches dealt round robin) and OUT_DIR/compile_commands.json for them, and prints the paths
to lint: the batch sources, then (to lint one by one) the files the database does not build.
"""
import json
import os
import shlex
import sys

BATCH = 8


def flags_without_file(entry):
    """The entry's compiler arguments without its source and output, the key that groups sources."""
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    source = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
    key, skip = [], False
    for arg in args:
        if skip:
            skip = False
            continue
        if arg == "-o":
            skip = True
            continue
        if arg == "-c":
            continue
        if os.path.normpath(os.path.join(entry["directory"], arg)) == source:
            continue
        key.append(arg)
    return entry["directory"], tuple(key)


def main():
    database_dir, out_dir, shard, shards, files = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5:]
    with open(os.path.join(database_dir, "compile_commands.json"), encoding="utf-8") as f:
        database = json.load(f)
    by_file = {os.path.normpath(os.path.join(e["directory"], e["file"])): e for e in database}
    groups, unbuilt = {}, []
    for name in sorted(files):
        path = os.path.abspath(name)
        entry = by_file.get(path)
        if entry is None:
            unbuilt.append(name)
            continue
        groups.setdefault(flags_without_file(entry), []).append(path)
    batches = []
    for (directory, key), members in sorted(groups.items(), key=lambda item: item[1][0]):
        for start in range(0, len(members), BATCH):
            batches.append((directory, key, members[start:start + BATCH]))
    commands, to_lint = [], []
    for index, (directory, key, members) in enumerate(batches):
        if index % shards != shard - 1:
            continue
        batch = os.path.join(out_dir, f"tidy_batch_{index}.cpp")
        with open(batch, "w", encoding="utf-8") as f:
            for member in members:
                f.write(f'#include "{member}"  // NOLINT(bugprone-suspicious-include)\n')
        commands.append({"directory": directory, "arguments": list(key) + ["-c", batch], "file": batch})
        to_lint.append(batch)
    to_lint += [name for position, name in enumerate(unbuilt) if position % shards == shard - 1]
    with open(os.path.join(out_dir, "compile_commands.json"), "w", encoding="utf-8") as f:
        json.dump(commands + database, f)
    print("\n".join(to_lint))


if __name__ == "__main__":
    main()
