#!/bin/sh
# test-determinism.sh OUTDIR [--update] -- the determinism corpus
# (tests/determinism/corpus.c) built for every target of the contract
# (docs/c.md, "Determinism") and run there; each target's hash of each
# function must equal tests/golden/corpus.txt. Prints
# "determinism: N passed, M failed" (one per target and function) and names
# each target and function that differs. --update writes the golden file
# from the first target instead (after a change that moves bits on
# purpose: every target must then agree with it again).
#
# Targets: x86-64 with gcc and clang at -O0, -O2, -O3 and -O3 -march=native
# (FMA and AVX where this CPU has them); x86-64 on a CPU without AVX or FMA
# (qemu-x86_64 -cpu Nehalem: the other side of every run-time dispatch,
# glibc's too); i686 with SSE2 arithmetic (run under qemu-i386: the
# kernel may run no 32-bit programs); aarch64 (Debian's cross compiler,
# qemu-aarch64). The programs are static, so qemu-user needs no sysroot.
out=${1:-build/det}
update=$2
golden=tests/golden/corpus.txt
src="tests/determinism/corpus.c $(echo src/core/spl_*.c)"
warn="-std=c99 -Wall -Wextra -pedantic -ffp-contract=off -fno-fast-math"
mkdir -p "$out" || exit 1

passed=0 failed=0 first=""
# name|compiler and flags|how to run
while IFS='|' read -r name cc run; do
  # shellcheck disable=SC2086
  if ! $cc $warn -Isrc/core $src -lm -o "$out/corpus-$name" \
       >"$out/$name.log" 2>&1; then
    cat "$out/$name.log"
    echo "determinism: $name: does not build"; failed=$((failed + 1))
    continue
  fi
  # shellcheck disable=SC2086
  if ! $run "$out/corpus-$name" >"$out/$name.txt" 2>"$out/$name.err" \
       </dev/null; then
    cat "$out/$name.err"
    echo "determinism: $name: the corpus failed"; failed=$((failed + 1))
  fi
  echo "determinism: $name: $(sed -n 's/^batch kernel: /batch kernel /p' \
    "$out/$name.err")"
  [ -z "$first" ] && first=$name
  if [ "$update" = --update ] && [ "$name" = "$first" ]; then
    cp "$out/$name.txt" "$golden" && echo "determinism: $golden from $name"
  fi
  while read -r fn want; do
    got=$(sed -n "s/^$fn //p" "$out/$name.txt")
    if [ "$got" = "$want" ]; then passed=$((passed + 1))
    else
      echo "determinism: $name: $fn differs (${got:-missing}, golden $want)"
      failed=$((failed + 1))
    fi
  done <"$golden"
done <<EOF
gcc-O2|gcc -O2|
gcc-O0|gcc -O0|
gcc-O3|gcc -O3|
gcc-O3-native|gcc -O3 -march=native|
clang-O0|clang -O0|
clang-O2|clang -O2|
clang-O3|clang -O3|
clang-O3-native|clang -O3 -march=native|
x86_64-nehalem|gcc -O2 -static|qemu-x86_64 -cpu Nehalem
i686-sse2|gcc -O2 -m32 -msse2 -mfpmath=sse -static|qemu-i386
aarch64|aarch64-linux-gnu-gcc -O2 -static|qemu-aarch64
EOF
echo "determinism: $passed passed, $failed failed"
[ "$failed" = 0 ]
