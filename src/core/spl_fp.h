/*
** spl_fp.h -- the core's floating-point contract, in the source: no
** multiply-add is contracted into a fused one (FMA rounds once where the
** code rounds twice, so a contracting build gives other bits). The build
** files pass -ffp-contract=off as well; this holds for builds they do not
** drive (LuaRocks' builtin backend passes only its own CFLAGS; a host's
** own build of the sources). Included before any code by every file of
** the core, through the first private header it includes. Not installed.
**
** GCC defaults to contracting outside ISO mode (-std=gnu*), and on
** aarch64 (or x86-64 with -mfma) it then fuses; "#pragma GCC optimize"
** turns that off for every function after it. Clang honours the standard
** pragma (unless told -ffp-contract=fast, which the contract forbids).
*/
#ifndef SPL_FP_H
#define SPL_FP_H

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize ("fp-contract=off")
#else
#pragma STDC FP_CONTRACT OFF
#endif

#endif
