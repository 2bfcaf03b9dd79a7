#!/bin/sh
# Fails when a Catch test name holds a ';': CTest splits such a name into names that match no
# test case, so the test would "pass" without running.
#   tests/check_test_names.sh build/release/tests/core/core_tests ...
status=0
for exe in "$@"; do
  # Catch2 v2 exits with the number of names listed, so the status says nothing here.
  names=$("$exe" --list-test-names-only)
  [ -n "$names" ] || { echo "$exe: lists no test names" >&2; exit 1; }
  bad=$(printf '%s\n' "$names" | grep ';')
  if [ -n "$bad" ]; then
    printf '%s: test names with a semicolon:\n%s\n' "$exe" "$bad" >&2
    status=1
  fi
done
exit "$status"
