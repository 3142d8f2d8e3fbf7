#!/bin/sh
# check-fp-contract.sh CC FLAGS FUSED SRC... -- the core's sources, compiled
# with CC and FLAGS (flags that let the compiler fuse: GNU mode, a CPU with
# FMA, no -ffp-contract), must hold no fused multiply-add: spl_fp.h keeps
# them apart whatever the build. FUSED is the pattern of the target's
# fused instructions. A probe without spl_fp.h is compiled first and must
# fuse, so that a compiler that never fuses cannot pass for one that obeys.
cc=$1; flags=$2; fused=$3; shift 3
tmp=${TMPDIR:-/tmp}/fpcheck.$$
mkdir -p "$tmp" || exit 1
trap 'rm -rf "$tmp"' EXIT
printf 'double f (double a, double b, double c);\n%s\n' \
  'double f (double a, double b, double c) { return a * b + c; }' >"$tmp/probe.c"
$cc $flags -S -o "$tmp/probe.s" "$tmp/probe.c" || exit 1
if ! grep -Eq "$fused" "$tmp/probe.s"; then
  echo "fp-contract: $cc $flags does not fuse a * b + c: no check"; exit 1
fi
bad=0
for f in "$@"; do
  $cc $flags -Isrc/core -S -o "$tmp/out.s" "$f" || exit 1
  n=$(grep -Ec "$fused" "$tmp/out.s")
  if [ "$n" != 0 ]; then echo "fp-contract: $f: $n fused multiply-adds ($cc)"; bad=$((bad + 1)); fi
done
echo "fp-contract ($cc): $(($# - bad)) passed, $bad failed"
[ "$bad" = 0 ]
