#!/bin/sh
# run-tests.sh CMD... -- run each test command, show its output, and end
# with one line counting every test of every suite: "tests: N passed, M
# failed". Understands cmocka's and busted's closing lines.
passed=0
failed=0
status=0
log=$(mktemp)
for cmd in "$@"; do
  echo "== $cmd"
  sh -c "$cmd" >"$log" 2>&1
  rc=$?
  cat "$log"
  # cmocka: "[  PASSED  ] 6 test(s)." and "[  FAILED  ] 1 test(s), ..."
  p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
  f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
  # busted: "12 successes / 0 failures / 0 errors / 0 pending : 0.1 seconds"
  bs=$(sed -n 's/^\([0-9]*\) success.* \([0-9]*\) failure.* \([0-9]*\) error.*/\1 \2 \3/p' "$log" | tail -1)
  if [ -n "$bs" ]; then
    p=$(echo "$bs" | cut -d' ' -f1)
    f=$(echo "$bs" | awk '{ print $2 + $3 }')
  fi
  # anything else: a plain "N passed, M failed" line
  pf=$(sed -n 's/.* \([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\1 \2/p' "$log" | tail -1)
  if [ -z "$p$f" ] && [ -n "$pf" ]; then
    p=$(echo "$pf" | cut -d' ' -f1)
    f=$(echo "$pf" | cut -d' ' -f2)
  fi
  [ -z "$p" ] && p=0
  [ -z "$f" ] && f=0
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi  # a crash counts
  passed=$((passed + p))
  failed=$((failed + f))
  [ "$rc" -ne 0 ] && status=1
done
rm -f "$log"
echo "tests: $passed passed, $failed failed"
exit $status
