#!/usr/bin/env bash
# tools/lint.sh tidy must fail whenever clang-tidy does not give a clean answer: when it is missing,
# when it crashes or cannot compile a source (non-zero exit), and when it reports a finding. A
# stand-in clang-tidy on PATH plays each case against the real script and compile database.
# Usage: lint_self_test.sh BUILD_DIR
set -uo pipefail
build_dir=${1:?usage: lint_self_test.sh BUILD_DIR}
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# Runs the lint's first shard of 8 with PATH = $1 (prepended) and checks its exit status and output.
expect() {
  local name=$1 path_dir=$2 want_status=$3 want_text=$4
  local out status
  out=$(PATH="$path_dir:$PATH" bash "$root/tools/lint.sh" tidy "$build_dir" 1/8 2>&1)
  status=$?
  if [[ $status -ne $want_status ]] || [[ $out != *"$want_text"* ]]; then
    echo "FAIL $name: exit $status (want $want_status), output:"
    echo "$out" | tail -5
    failures=$((failures + 1))
  else
    echo "ok   $name: exit $status, \"$want_text\""
  fi
}

make_fake() {  # $1: directory, $2: the script's body
  mkdir -p "$1"
  printf '#!/bin/sh\n%s\n' "$2" >"$1/clang-tidy"
  chmod +x "$1/clang-tidy"
}

make_fake "$work/crash" 'echo "Segmentation fault (core dumped)" >&2; exit 139'
make_fake "$work/error" 'echo "1 error generated." >&2; echo "Error while processing /x.cpp." >&2; exit 1'
make_fake "$work/finding" 'echo "/x.cpp:3:5: warning: invalid case style for variable BadName [readability-identifier-naming]"; exit 0'
make_fake "$work/clean" 'exit 0'
expect "clang-tidy crashes" "$work/crash" 1 "clang-tidy: failed"
expect "a source does not compile" "$work/error" 1 "Error while processing"
expect "a finding" "$work/finding" 1 "clang-tidy: findings above"
expect "clean" "$work/clean" 0 "clang-tidy: clean"

# Missing: a PATH with everything the script needs but clang-tidy.
mkdir -p "$work/bin"
for tool in bash python3 git sed grep mktemp rm nproc xargs cat dirname; do
  ln -sf "$(command -v "$tool")" "$work/bin/$tool"
done
out=$(PATH="$work/bin" bash "$root/tools/lint.sh" tidy "$build_dir" 1/8 2>&1)
status=$?
if [[ $status -ne 2 ]] || [[ $out != *"clang-tidy is not installed"* ]]; then
  echo "FAIL clang-tidy missing: exit $status, output: $out"
  failures=$((failures + 1))
else
  echo "ok   clang-tidy missing: exit 2"
fi
((failures == 0)) || { echo "$failures lint case(s) did not fail as they should"; exit 1; }
echo "lint self-test: every failure is reported"
