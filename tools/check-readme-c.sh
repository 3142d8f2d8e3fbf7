#!/bin/sh
# check-readme-c.sh CC CFLAGS LIB -- compile and run the README's C example,
# wrapped in main(), so that it cannot rot.
set -e
out=build/readme_example
mkdir -p build
awk '/^```c$/ { on = 1; next } /^```$/ { on = 0 } on' README.md > $out.body
{
  echo '#include <stdio.h>'
  grep '^#include' $out.body
  echo 'int main (void) {'
  grep -v '^#include' $out.body
  echo '  return 0;'
  echo '}'
} > $out.c
$1 $2 -Isrc/core $out.c $3 -lm -o $out
./$out
echo "readme C example: 1 passed, 0 failed"
