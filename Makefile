# Makefile -- libspline (the C core, no Lua needed) and the Lua 5.4 module
# "spline" (spline.core in C, lua/spline/*.lua on top).
#
#   make            the static and shared core, the Lua module, and the
#                   binding as a library for C hosts (spline-lua5.4)
#   make test       installs what is missing, then every test: the cmocka
#                   suites, the busted specs under Lua 5.4 and under LuaJIT
#                   (through the FFI path), the LÖVE example's self-test
#                   headless, the rockspec in a scratch tree, an install
#                   check, the embedding host
#   make love       the LÖVE example (examples/love), on the LuaJIT module
#   make demo       installs what is missing, then runs the examples
#   make test-compat  the specs under Lua 5.3, 5.1 and LuaJIT 2.1
#   make test-determinism  the same bits with gcc and clang at -O0..-O3, on
#                   a CPU without AVX or FMA, i686 and aarch64 (qemu-user)
#   make sanitize   the tests under ASan + UBSan, the threads test under TSan
#   make memcheck   the tests under valgrind
#   make fuzz       the libFuzzer target for FUZZ_SECONDS (default 60)
#   make bench, make bench-lua   timings (never part of make test)
#   make embed, make pictures    the static host; the README's PNGs
#   make env        the LUA_PATH/LUA_CPATH lines for this checkout
#   make install    PREFIX=/usr/local DESTDIR= (both honoured); the
#                   library, the module and the `spline` command
#   make uninstall, make clean
#
# Every location is a variable, so LuaRocks or a packager can override it.

PREFIX ?= /usr/local
DESTDIR ?=
LIBDIR ?= $(PREFIX)/lib
INCDIR ?= $(PREFIX)/include
BINDIR ?= $(PREFIX)/bin
LUA_VERSION ?= 5.4
LUA ?= lua$(LUA_VERSION)
LUA_INCDIR ?= /usr/include/lua$(LUA_VERSION)
LUA_CMODDIR ?= $(LIBDIR)/lua/$(LUA_VERSION)
LUA_MODDIR ?= $(PREFIX)/share/lua/$(LUA_VERSION)
LUALIB = spline-lua$(LUA_VERSION)
BUSTED ?= busted
LUAROCKS ?= luarocks

CC ?= cc
AR ?= ar
CFLAGS ?= -O2 -g
LIBFLAG ?= -shared
CWARNS = -Wall -Wextra -pedantic -Wmissing-prototypes -Wstrict-prototypes \
         -Wshadow -Wcast-align -Wpointer-arith -Wc++-compat -Wformat=2
# The same bits on every target (docs/c.md, "Determinism"): no fused
# multiply-add, no fast-math, whatever CFLAGS says (after it, so it wins;
# src/core/spl_fp.h says the same in the source). Every compile line of
# the core has it.
FPFLAGS = -ffp-contract=off -fno-fast-math
ALL_CFLAGS = -std=c99 $(CWARNS) $(CFLAGS) $(FPFLAGS) -fPIC

TEST_PKGS = gcc g++ make pkg-config lua5.4 liblua5.4-dev libcmocka-dev \
            lua-busted luarocks librsvg2-bin luajit libluajit-5.1-dev love xvfb \
            xauth
DEMO_PKGS = gcc make lua5.4 liblua5.4-dev

B = build
# The version: SPL_VERSION_MAJOR.MINOR.PATCH of src/core/spline.h, which
# the pkg-config files, spline._VERSION and CHANGELOG.md carry too (make
# version-check, part of make test).
VERSION := $(shell awk '/^\#define SPL_VERSION_(MAJOR|MINOR|PATCH) / { v[$$2] = $$3 } \
  END { print v["SPL_VERSION_MAJOR"] "." v["SPL_VERSION_MINOR"] "." v["SPL_VERSION_PATCH"] }' \
  src/core/spline.h)
# The two halves: the core (src/core, no Lua) and the binding (src/lua);
# what uses only the core is built with -Isrc/core alone.
INC = -Isrc/core -Isrc/lua
CORE_SRC = $(wildcard src/core/spl_*.c)
CORE_OBJ = $(CORE_SRC:src/core/%.c=$(B)/obj/%.o)
CORE_HDR = $(wildcard src/core/*.h)
C_TESTS = rot scipy identities eval errors memory blend rules edit index numbers \
          threads big geometry attach semantics null energy length bvh frames \
          tess paths smooth surface bezier ties sweep keys detmath simd random
C_TEST_BIN = $(C_TESTS:%=$(B)/test_%)

.PHONY: all lib module test check env test-c test-lua test-rock demo run-demo \
        layers-check eval-only-check version-check \
        test-compat test-determinism sanitize san-check tsan-check memcheck \
        bench-build-check \
        fuzz embed \
        plots-check pictures svg-npm-check mesh-check \
        bench bench-lua install hostlib love test-love \
        uninstall clean

all: lib module hostlib

lib: $(B)/libspline.a $(B)/libspline.so
module: $(B)/spline/core.so
hostlib: $(B)/lib$(LUALIB).a $(B)/lib$(LUALIB).so

$(B)/obj/spl_%.o: src/core/spl_%.c $(CORE_HDR)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

# The binding's files are the only ones that see a Lua header.
LUA_SRC = $(wildcard src/lua/lua_*.c)
LUA_HDR = $(wildcard src/lua/*.h)
LUA_MODS = $(wildcard lua/spline/*.lua)
CLI_MODS = $(wildcard lua/spline/cli/*.lua)
DRAW_MODS = $(wildcard lua/spline/draw/*.lua)
LUA_OBJ = $(LUA_SRC:src/lua/%.c=$(B)/obj/%.o)

$(B)/obj/lua_%.o: src/lua/lua_%.c $(LUA_HDR) src/core/spline.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -Isrc/core -I$(LUA_INCDIR) -c $< -o $@

$(B)/libspline.a: $(CORE_OBJ)
	@rm -f $@
	$(AR) rcs $@ $(CORE_OBJ)

$(B)/libspline.so: $(CORE_OBJ)
	$(CC) $(LIBFLAG) -Wl,-soname,libspline.so.0 $(CORE_OBJ) -lm -o $@

# The module carries its own copy of the core: nothing else to install.
$(B)/spline/core.so: $(LUA_OBJ) $(CORE_OBJ)
	@mkdir -p $(@D)
	$(CC) $(LIBFLAG) $^ -lm -o $@

# The binding as a library for C hosts (src/lua/spline_lua.h, pkg-config
# spline-lua5.4): the module's objects on the shared core; Lua is the
# host's own.

$(B)/lib$(LUALIB).a: $(LUA_OBJ)
	@rm -f $@
	$(AR) rcs $@ $(LUA_OBJ)

$(B)/lib$(LUALIB).so: $(LUA_OBJ) $(B)/libspline.so
	$(CC) $(LIBFLAG) -Wl,-soname,lib$(LUALIB).so.0 $(LUA_OBJ) -L$(B) \
	  -l:libspline.so -lm -o $@

$(B)/test_%: tests/c/test_%.c tests/c/helpers.h tests/c/scipy_ref.h tests/c/scipy_rules.h tests/c/scipy_geom.h tests/c/scipy_smooth.h tests/c/scipy_rot.h tests/c/tied_smooth.h tests/c/smooth_helpers.h $(B)/libspline.a
	$(CC) $(ALL_CFLAGS) -Isrc/core $< $(B)/libspline.a -lcmocka -lm -lpthread -o $@

# The module under a failing allocator, in a C host (tests/c/test_lua_oom.c).
$(B)/test_lua_oom: tests/c/test_lua_oom.c tests/c/helpers.h src/lua/spline_lua.h \
                   $(LUA_OBJ) $(B)/libspline.a
	$(CC) $(ALL_CFLAGS) $(INC) -I$(LUA_INCDIR) $< $(LUA_OBJ) $(B)/libspline.a \
	  -llua$(LUA_VERSION) -lcmocka -lm -o $@

# The host API (src/lua/spline_lua.h), linked as a host links it.
$(B)/test_lua_host: tests/c/test_lua_host.c tests/c/helpers.h src/lua/spline_lua.h \
                    $(B)/lib$(LUALIB).a $(B)/libspline.a
	$(CC) $(ALL_CFLAGS) $(INC) -I$(LUA_INCDIR) $< $(B)/lib$(LUALIB).a \
	  $(B)/libspline.a -llua$(LUA_VERSION) -lcmocka -lm -o $@

# The layers (src/LAYERS), per part: every object's dependencies run down
# them; the core alone, then the binding on top of it.
layers-check: $(CORE_OBJ) $(LUA_OBJ)
	@LAYERS_PART=core sh tools/check-layers.sh src/LAYERS $(CORE_OBJ)
	@LAYERS_PART=lua sh tools/check-layers.sh src/LAYERS $(CORE_OBJ) $(LUA_OBJ)

# An evaluate-only program linked from the evaluation layers alone: a block
# baked by the whole library must evaluate the same, bit for bit.
EVAL_ONLY_OBJ = $(addprefix $(B)/obj/,spl_status.o spl_kinds.o spl_block.o \
                  spl_knots.o \
                  spl_segment.o spl_index.o spl_eval_simd.o spl_eval_random.o \
                  spl_eval.o \
                  spl_attach.o)

$(B)/eval_only: tests/c/eval_only.c $(EVAL_ONLY_OBJ)
	$(CC) $(ALL_CFLAGS) -Isrc/core $< $(EVAL_ONLY_OBJ) -lm -o $@

$(B)/bake: tests/c/bake.c $(B)/libspline.a
	$(CC) $(ALL_CFLAGS) -Isrc/core $< $(B)/libspline.a -lm -o $@

eval-only-check: $(B)/eval_only $(B)/bake
	@./$(B)/bake $(B)/baked.block $(B)/baked.values
	@./$(B)/eval_only $(B)/baked.block $(B)/baked.values

# The benchmarks' sources still build (they are not run by make test, so
# nothing else would notice that a change broke them): bench.c without
# GSL (its mallocs uncast: C, not C++), floor.c against Lua 5.4, with the
# project's warnings.
bench-build-check: lib
	@mkdir -p $(B)/benchcheck
	@$(CC) -std=c99 $(CWARNS) -Wno-c++-compat -O2 $(FPFLAGS) -Isrc/core bench/bench.c \
	  $(B)/libspline.a -lm -o $(B)/benchcheck/bench
	@$(CC) -std=c99 $(CWARNS) -O2 $(FPFLAGS) -fPIC $(LIBFLAG) $(INC) -I$(LUA_INCDIR) \
	  bench/floor.c -ldl -o $(B)/benchcheck/floor.so
	@echo "bench-build: 2 passed, 0 failed"

# The version where it is written down: the pkg-config files as installed,
# the Lua module's _VERSION, the newest entry of CHANGELOG.md and
# docs/lua.md's mention, each against spline.h's numbers.
version-check: module
	@for f in spline.pc.in spline-lua.pc.in; do sed $(PC_SUBST) $$f \
	  | grep -qx "Version: $(VERSION)" || { echo "version: $$f"; exit 1; }; done
	@LUA_CPATH="./$(B)/?.so" \
	  $(LUA) -e 'assert(require("spline.core")._VERSION == "spline $(VERSION)")'
	@sed -n 's/^## \([0-9][^ ]*\).*/\1/p' CHANGELOG.md | head -1 \
	  | grep -qx "$(VERSION)" || { echo "version: CHANGELOG.md"; exit 1; }
	@grep -q '`"spline $(VERSION)"`' docs/lua.md \
	  || { echo "version: docs/lua.md"; exit 1; }
	@echo "version $(VERSION): 1 passed, 0 failed"

# ---------------------------------------------------------------- tests

test:
	@sh tools/ensure-deps.sh $(TEST_PKGS)
	@$(MAKE) --no-print-directory check

check: all $(C_TEST_BIN) $(B)/test_lua_oom $(B)/test_lua_host \
       $(B)/jit/spline/core.so
	@sh tools/run-tests.sh \
	  "$(MAKE) --no-print-directory layers-check" \
	  "$(MAKE) --no-print-directory eval-only-check" \
	  "$(MAKE) --no-print-directory version-check" \
	  "$(MAKE) --no-print-directory bench-build-check" \
	  $(C_TEST_BIN:%=./%) ./$(B)/test_lua_oom ./$(B)/test_lua_host \
	  "$(BUSTED) --lua=$(LUA) tests/spec" \
	  "$(BUSTED) --lua=$(LUAJIT) --cpath='./$(B)/jit/?.so' tests/spec" \
	  "$(MAKE) --no-print-directory test-love" \
	  "sh tools/check-readme-c.sh '$(CC)' '$(ALL_CFLAGS)' $(B)/libspline.a" \
	  "$(MAKE) --no-print-directory test-rock" \
	  "sh tests/install_check.sh '$(MAKE)' $(LUA)" \
	  "$(MAKE) --no-print-directory embed" \
	  "sh tools/check-env.sh '$(MAKE)' $(LUA)" \
	  "$(MAKE) --no-print-directory plots-check" \
	  "$(MAKE) --no-print-directory svg-npm-check" \
	  "$(MAKE) --no-print-directory mesh-check"

# SVG path data against an independent implementation, svg-path-properties
# from the npm registry, installed into build/npm: lengths and points at
# lengths of tests/data/svg_paths.txt (tests/svg_lengths.js prints its,
# tests/svg_lengths_check.lua compares). Skipped with a notice where node,
# npm or the registry is not there.
svg-npm-check: module
	@if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; \
	then echo "svg-npm-check: skipped (node or npm is not installed)"; exit 0; fi; \
	if [ ! -d $(B)/npm/node_modules/svg-path-properties ] && ! timeout 300 \
	    npm install --silent --no-audit --no-fund --prefix $(B)/npm \
	    svg-path-properties >/dev/null 2>&1; then \
	  echo "svg-npm-check: skipped (the npm registry cannot be reached)"; \
	  exit 0; fi; \
	node tests/svg_lengths.js $(B)/npm/node_modules tests/data/svg_paths.txt \
	  > $(B)/npm/lengths.txt && \
	LUA_PATH="$(CURDIR)/lua/?.lua;$(CURDIR)/lua/?/init.lua;;" \
	LUA_CPATH="$(CURDIR)/$(B)/?.so;;" $(LUA) tests/svg_lengths_check.lua \
	  tests/data/svg_paths.txt $(B)/npm/lengths.txt

test-c: $(C_TEST_BIN)
	@sh tools/run-tests.sh $(C_TEST_BIN:%=./%)

test-lua: module
	$(BUSTED) --lua=$(LUA) tests/spec

# The rockspec, built offline from a copy of the sources (luarocks' builtin
# backend compiles in place) into a scratch tree, then required from there.
test-rock:
	@for f in $(CORE_SRC) $(LUA_SRC) $(LUA_MODS) $(CLI_MODS) $(DRAW_MODS) bin/spline; do \
	  grep -q "\"$$f\"" rockspec/spline-scm-1.rockspec \
	    || { echo "rockspec: $$f is not listed"; exit 1; }; done
	@rm -rf $(B)/rocksrc $(B)/rocktree && mkdir -p $(B)/rocksrc
	@cp -r src lua bin rockspec $(B)/rocksrc/
	@cd $(B)/rocksrc && $(LUAROCKS) --lua-version $(LUA_VERSION) \
	  --tree $(CURDIR)/$(B)/rocktree make rockspec/spline-scm-1.rockspec \
	  >$(CURDIR)/$(B)/rock.log 2>&1 || { cat $(CURDIR)/$(B)/rock.log; exit 1; }
	@cd /tmp && \
	  LUA_PATH="$(CURDIR)/$(B)/rocktree/share/lua/$(LUA_VERSION)/?.lua;$(CURDIR)/$(B)/rocktree/share/lua/$(LUA_VERSION)/?/init.lua" \
	  LUA_CPATH="$(CURDIR)/$(B)/rocktree/lib/lua/$(LUA_VERSION)/?.so" \
	  $(LUA) $(CURDIR)/tests/rock_check.lua >$(CURDIR)/$(B)/rock.out; \
	  rc=$$?; cat $(CURDIR)/$(B)/rock.out; exit $$rc
	@grep -q "^rock: spline $(VERSION) from " $(B)/rock.out \
	  || { echo "rock: not version $(VERSION)"; exit 1; }
	@$(B)/rocktree/bin/spline metrics $(CURDIR)/tests/data/points.csv \
	  | grep -q "^energy " && echo "rock: the spline command runs"

# The module for LuaJIT (2.1, as LÖVE and Defold have it), in build/jit:
# the specs run under it through the FFI path, and the LÖVE example and
# bench-lua load it.
LUAJIT ?= luajit
LUAJIT_INCDIR ?= /usr/include/luajit-2.1
JIT_PKGS = luajit libluajit-5.1-dev

$(B)/jit/spline/core.so: $(LUA_SRC) $(CORE_SRC) $(CORE_HDR) $(LUA_HDR)
	@mkdir -p $(@D)
	$(CC) -std=c99 $(CWARNS) $(CFLAGS) $(FPFLAGS) -fPIC $(LIBFLAG) $(INC) \
	  -I$(LUAJIT_INCDIR) $(LUA_SRC) $(CORE_SRC) -lm -o $@

# The LÖVE example (examples/love) on the LuaJIT module: `make love` runs
# it; `make test-love` runs its scripted self-test headless (edits and
# option changes, the curve's pixels checked against s:eval, a screenshot
# in build/love/selftest.png, the mean frame time).
LOVE ?= love
LOVE_PKGS = love xvfb xauth

love: $(B)/jit/spline/core.so
	@sh tools/ensure-deps.sh $(LOVE_PKGS)
	$(LOVE) examples/love

test-love: $(B)/jit/spline/core.so
	@sh tools/ensure-deps.sh $(LOVE_PKGS)
	@mkdir -p $(B)/love
	@timeout 300 xvfb-run -a -s "-screen 0 800x600x24" $(LOVE) examples/love \
	  --selftest $(CURDIR)/$(B)/love/selftest.png

# make test-compat: the module built against Lua 5.3, 5.1 and LuaJIT 2.1
# (src/lua/lua_compat.h), and the busted specs under each.
COMPAT_PKGS = lua5.3 liblua5.3-dev lua5.1 liblua5.1-0-dev luajit \
              libluajit-5.1-dev lua-busted
COMPAT = 5.3:lua5.3:/usr/include/lua5.3 5.1:lua5.1:/usr/include/lua5.1 \
         jit:luajit:/usr/include/luajit-2.1

test-compat:
	@sh tools/ensure-deps.sh $(COMPAT_PKGS)
	@for c in $(COMPAT); do \
	  v=$${c%%:*}; rest=$${c#*:}; lua=$${rest%%:*}; inc=$${rest#*:}; \
	  mkdir -p $(B)/compat-$$v/spline; \
	  $(CC) -std=c99 $(CWARNS) -O2 $(FPFLAGS) -fPIC $(LIBFLAG) $(INC) -I$$inc \
	    $(LUA_SRC) $(CORE_SRC) -lm -o $(B)/compat-$$v/spline/core.so || exit 1; \
	done
	@sh tools/run-tests.sh $(foreach c,$(COMPAT),"$(word 2,$(subst :, ,$(c))) -e 'print(\"compat: \" .. (jit and jit.version or _VERSION))' && $(BUSTED) --lua=$(word 2,$(subst :, ,$(c))) --cpath='./$(B)/compat-$(word 1,$(subst :, ,$(c)))/?.so' tests/spec")

# make test-determinism: the same bits on every target (docs/c.md,
# "Determinism"). First no core file may hold a fused multiply-add when
# compiled the way that fuses most (GNU C, FMA in the CPU, no
# -ffp-contract: spl_fp.h must keep them apart), with gcc and clang for
# x86-64 and gcc for aarch64; then the corpus (tests/determinism/corpus.c)
# built and run for every target (tools/test-determinism.sh lists them),
# each hash equal to tests/golden/corpus.txt.
DET_PKGS = gcc clang qemu-user gcc-aarch64-linux-gnu libc6-dev-arm64-cross \
           libc6-dev-i386 lib32gcc-12-dev
X86_FUSED = '^\s+vfn?m(add|sub)'
ARM_FUSED = '^\s+fn?m(add|sub)\s'

test-determinism:
	@sh tools/ensure-deps.sh $(DET_PKGS)
	@sh tools/check-fp-contract.sh gcc "-std=gnu99 -O2 -march=haswell" \
	  $(X86_FUSED) $(CORE_SRC)
	@sh tools/check-fp-contract.sh clang "-O2 -march=haswell" $(X86_FUSED) \
	  $(CORE_SRC)
	@sh tools/check-fp-contract.sh aarch64-linux-gnu-gcc "-O2" $(ARM_FUSED) \
	  $(CORE_SRC)
	@sh tools/test-determinism.sh $(B)/det

# ---------------------------------------------------------------- robustness

# make sanitize: every cmocka suite and the busted specs under ASan and
# UBSan (the module loaded into lua5.4 with the sanitizer runtime
# preloaded), and the threads test under TSan. Built apart, in build/asan
# and build/tsan.
ASAN_FLAGS = -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined \
             -fno-sanitize-recover=all
TSAN_FLAGS = -O1 -g -fsanitize=thread
SAN_PRELOAD = $$($(CC) -print-file-name=libasan.so) $$($(CC) -print-file-name=libubsan.so)

sanitize:
	@sh tools/ensure-deps.sh $(TEST_PKGS)
	@$(MAKE) --no-print-directory B=$(B)/asan CFLAGS="$(ASAN_FLAGS)" san-check
	@$(MAKE) --no-print-directory B=$(B)/tsan CFLAGS="$(TSAN_FLAGS)" tsan-check

san-check: all $(C_TEST_BIN) $(B)/test_lua_oom $(B)/test_lua_host
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  sh tools/run-tests.sh $(C_TEST_BIN:%=./%) ./$(B)/test_lua_oom \
	  ./$(B)/test_lua_host \
	  "LD_PRELOAD=\"$(SAN_PRELOAD)\" ASAN_OPTIONS=detect_leaks=0 $(BUSTED) --lua=$(LUA) --cpath='./$(B)/?.so' tests/spec"

tsan-check: $(B)/test_threads $(B)/test_sweep
	@TSAN_OPTIONS=halt_on_error=1 sh tools/run-tests.sh ./$(B)/test_threads \
	  ./$(B)/test_sweep

# make memcheck: valgrind over the cmocka suites (but the 1e7-point one) and
# a busted run: no error, no byte definitely or indirectly lost.
VALGRIND = valgrind -q --error-exitcode=9 --leak-check=full \
           --errors-for-leak-kinds=definite,indirect \
           --show-leak-kinds=definite,indirect
# (test_detmath's truth is long double, which valgrind computes in double)
MEMCHECK_TESTS = $(filter-out $(B)/test_big $(B)/test_detmath,$(C_TEST_BIN)) \
                 $(B)/test_lua_oom \
                 $(B)/test_lua_host
# The spline command's specs run programs that are not ours: PNG rendering
# (librsvg, whose own allocations valgrind reports), the shell's tools, and
# node (the PNG comparison of spline convert's specs).
VALGRIND_SKIP = --trace-children-skip='*/rsvg-convert,*/stat,*/sleep,*/date,*/node'

memcheck: all $(MEMCHECK_TESTS)
	@sh tools/ensure-deps.sh $(TEST_PKGS) valgrind
	@sh tools/run-tests.sh $(MEMCHECK_TESTS:%="$(VALGRIND) ./%") \
	  "$(VALGRIND) --trace-children=yes $(VALGRIND_SKIP) $(BUSTED) --lua=$(LUA) tests/spec"

# make fuzz: the libFuzzer target (fuzz/fuzz_spline.c) with ASan and UBSan,
# from a copy of the committed seed corpus, for FUZZ_SECONDS; then the Lua
# API's differential fuzzer for FUZZ_LUA_CASES cases.
FUZZ_SECONDS ?= 60
FUZZ_CC ?= clang
# the Lua API's differential fuzzer (tests/spec/fuzz_spec.lua): make test
# runs 300 cases; make fuzz this many, from a seed that changes daily
FUZZ_LUA_CASES ?= 3000
FUZZ_LUA_SEED ?= $(shell date +%j)

fuzz:
	@sh tools/ensure-deps.sh clang libclang-rt-14-dev
	@mkdir -p $(B)/fuzz-corpus
	$(FUZZ_CC) -std=c99 -g -O1 $(FPFLAGS) -fsanitize=fuzzer,address,undefined \
	  -fno-sanitize-recover=all -Isrc/core fuzz/fuzz_spline.c $(CORE_SRC) -lm \
	  -o $(B)/fuzz_spline
	@cp fuzz/corpus/* $(B)/fuzz-corpus/
	./$(B)/fuzz_spline -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
	  -artifact_prefix=$(B)/ $(B)/fuzz-corpus fuzz/corpus 2>&1 \
	  | tee $(B)/fuzz.log | grep -E "^(#[0-9]+ *(INITED|DONE)|Done|stat::number_of_executed_units|==|SUMMARY)" ; \
	  grep -q "^Done" $(B)/fuzz.log && echo "fuzz: 1 passed, 0 failed"
	@SPLINE_FUZZ_CASES=$(FUZZ_LUA_CASES) SPLINE_FUZZ_SEED=$(FUZZ_LUA_SEED) \
	  $(BUSTED) --lua=$(LUA) tests/spec/fuzz_spec.lua

# make env: the shell lines that let lua5.4 find the module in this
# checkout (eval "$(make -s env)"); tools/check-env.sh tests them.
env:
	@echo 'export LUA_PATH="$(CURDIR)/lua/?.lua;$(CURDIR)/lua/?/init.lua;;"'
	@echo 'export LUA_CPATH="$(CURDIR)/$(B)/?.so;;"'

# ---------------------------------------------------------------- demo

demo:
	@sh tools/ensure-deps.sh $(DEMO_PKGS)
	@$(MAKE) --no-print-directory run-demo

EXAMPLES = quickstart yx animation catmullrom camera smooth

run-demo: all $(B)/quickstart_c
	@for e in $(EXAMPLES); do echo "== examples/$$e.lua"; \
	  LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./$(B)/?.so" \
	  $(LUA) examples/$$e.lua || exit 1; echo; done
	@echo "== examples/quickstart.c"
	@./$(B)/quickstart_c

$(B)/quickstart_c: examples/quickstart.c $(B)/libspline.a
	$(CC) $(ALL_CFLAGS) -Isrc/core $< $(B)/libspline.a -lm -o $@

# The embedding example: Lua and the binding (the host library) linked in
# statically; the host evaluates the script's spline in C and checks its
# values against the script's.
LUA_STATIC ?= /usr/lib/x86_64-linux-gnu/liblua$(LUA_VERSION).a

$(B)/embed_host: examples/embed/host.c src/lua/spline_lua.h $(B)/lib$(LUALIB).a \
                 $(B)/libspline.a
	$(CC) $(ALL_CFLAGS) $(INC) -I$(LUA_INCDIR) $< $(B)/lib$(LUALIB).a \
	  $(B)/libspline.a $(LUA_STATIC) -lm -ldl -o $@

embed: $(B)/embed_host
	@./$(B)/embed_host examples/embed/level.lua lua \
	  && echo "embed: 1 passed, 0 failed"

# The pictures: examples/plot.lua writes SVGs, and `spline compare` the
# README's contact sheet; `make pictures` renders the committed PNGs
# (Debian's librsvg2-bin); `make test` checks the script runs.
# mesh-check: the glTF that `spline mesh` writes (a tube, and a rail of
# rect profile) through the Khronos glTF validator, npm's gltf-validator,
# installed into build/npm; when npm or its registry cannot be reached, a
# notice, and tests/spec/mesh_spec.lua's structural check of the file is
# the check.
mesh-check: module
	@mkdir -p $(B)/npm
	@[ -d $(B)/npm/node_modules/gltf-validator ] || ! command -v npm \
	  >/dev/null 2>&1 || timeout 300 npm install --prefix $(B)/npm --no-audit \
	  --no-fund gltf-validator >$(B)/npm/install.log 2>&1 || true
	@if [ -d $(B)/npm/node_modules/gltf-validator ] \
	    && command -v node >/dev/null 2>&1; then \
	  for p in circle:0.2 rect:0.4:0.1; do \
	    LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./$(B)/?.so" \
	      $(LUA) bin/spline mesh tests/data/helix.tsv --profile $$p \
	      -o $(B)/npm/mesh.glb && node tests/mesh_validate.js \
	      $(CURDIR)/$(B)/npm $(B)/npm/mesh.glb || exit 1; done; \
	else echo "mesh-check: skipped: gltf-validator could not be installed" \
	  "from npm (tests/spec/mesh_spec.lua checks the file's structure)"; fi

plots-check: module
	@mkdir -p $(B)/plots
	@LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./$(B)/?.so" \
	  $(LUA) examples/plot.lua $(B)/plots >/dev/null
	@LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./$(B)/?.so" \
	  $(LUA) examples/keys.lua $(B)/plots >/dev/null
	@for f in params ends periodic rules smooth keys; do \
	  grep -q "</svg>" $(B)/plots/$$f.svg || exit 1; done
	@echo "plots: 1 passed, 0 failed"

pictures: module
	@sh tools/ensure-deps.sh librsvg2-bin
	LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./$(B)/?.so" \
	  $(LUA) examples/plot.lua docs/img
	for f in params ends periodic rules; do \
	  rsvg-convert -w 640 docs/img/$$f.svg -o docs/img/$$f.png; done
	LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./$(B)/?.so" \
	  $(LUA) examples/keys.lua docs/img && rsvg-convert -w 1100 docs/img/keys.svg -o docs/img/keys.png
	cd tests/data && $(LUA) ../../bin/spline compare points.csv \
	  --vary param=uniform,chord,centripetal --vary tangents=c2,pchip \
	  --width 300 --height 190 --columns 3 -o ../../docs/img/compare.svg >/dev/null
	rsvg-convert docs/img/compare.svg -o docs/img/compare.png
	cd tests/data && $(LUA) ../../bin/spline plot mcycle.csv --knots-col times \
	  --dof 12 -o ../../docs/img/smooth_mcycle.svg 2>/dev/null
	LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./$(B)/?.so" \
	  $(LUA) examples/sweep.lua docs/img
	for f in tube road horn; do \
	  rsvg-convert -w 520 docs/img/sweep_$$f.svg -o docs/img/sweep_$$f.png; done

# ---------------------------------------------------------------- bench

# Not part of `make test`: timings are noisy. GSL (libgsl-dev) is for the
# benchmark only; without it the GSL columns say "skipped".
bench: lib
	@if [ -f /usr/include/gsl/gsl_spline.h ]; then \
	  $(CC) -std=c99 -O2 $(FPFLAGS) -DHAVE_GSL -Isrc/core bench/bench.c $(B)/libspline.a \
	    -lgsl -lgslcblas -lm -o $(B)/bench; \
	else \
	  echo "bench: libgsl-dev not installed (apt-get install libgsl-dev)"; \
	  $(CC) -std=c99 -O2 $(FPFLAGS) -Isrc/core bench/bench.c $(B)/libspline.a -lm \
	    -o $(B)/bench; \
	fi
	@./$(B)/bench

# bench-lua: the module against plain Lua under Lua 5.4, the per-frame
# lines (bench/per_frame.lua, a process of their own), then the three
# ratio lines: Lua 5.4's scalar call against a do-nothing C method and its
# batch against the C call (both references in bench/floor.c, built here),
# and LuaJIT's FFI path against plain Lua compiled by the same LuaJIT.
bench-lua: module $(B)/jit/spline/core.so
	@mkdir -p $(B)/benchlua
	@$(CC) -std=c99 $(CWARNS) -O2 $(FPFLAGS) -fPIC $(LIBFLAG) $(INC) -I$(LUA_INCDIR) \
	  bench/floor.c -ldl -o $(B)/benchlua/floor.so
	@$(LUA) bench/bench.lua
	@$(LUA) bench/per_frame.lua
	@$(LUAJIT) bench/jit.lua

# ---------------------------------------------------------------- install

PC_SUBST = -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' \
  -e 's|@INCDIR@|$(INCDIR)|' -e 's|@LUA_VERSION@|$(LUA_VERSION)|g' \
  -e 's|@VERSION@|$(VERSION)|'

install: all
	install -d $(DESTDIR)$(LIBDIR)/pkgconfig
	sed $(PC_SUBST) spline.pc.in > $(DESTDIR)$(LIBDIR)/pkgconfig/spline.pc
	sed $(PC_SUBST) spline-lua.pc.in \
	  > $(DESTDIR)$(LIBDIR)/pkgconfig/$(LUALIB).pc
	install -d $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCDIR) \
	  $(DESTDIR)$(LUA_CMODDIR)/spline $(DESTDIR)$(LUA_MODDIR)/spline
	install -m 644 $(B)/libspline.a $(DESTDIR)$(LIBDIR)/libspline.a
	install -m 755 $(B)/libspline.so $(DESTDIR)$(LIBDIR)/libspline.so.0
	ln -sf libspline.so.0 $(DESTDIR)$(LIBDIR)/libspline.so
	install -m 644 src/core/spline.h $(DESTDIR)$(INCDIR)/spline.h
	install -m 644 src/lua/spline_lua.h $(DESTDIR)$(INCDIR)/spline_lua.h
	install -m 644 $(B)/lib$(LUALIB).a $(DESTDIR)$(LIBDIR)/lib$(LUALIB).a
	install -m 755 $(B)/lib$(LUALIB).so $(DESTDIR)$(LIBDIR)/lib$(LUALIB).so.0
	ln -sf lib$(LUALIB).so.0 $(DESTDIR)$(LIBDIR)/lib$(LUALIB).so
	install -m 755 $(B)/spline/core.so $(DESTDIR)$(LUA_CMODDIR)/spline/core.so
	install -m 644 $(LUA_MODS) $(DESTDIR)$(LUA_MODDIR)/spline/
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LUA_MODDIR)/spline/cli
	install -m 644 $(CLI_MODS) $(DESTDIR)$(LUA_MODDIR)/spline/cli/
	install -d $(DESTDIR)$(LUA_MODDIR)/spline/draw
	install -m 644 $(DRAW_MODS) $(DESTDIR)$(LUA_MODDIR)/spline/draw/
	install -m 755 bin/spline $(DESTDIR)$(BINDIR)/spline

uninstall:
	rm -f $(DESTDIR)$(LIBDIR)/pkgconfig/spline.pc \
	  $(DESTDIR)$(LIBDIR)/libspline.a $(DESTDIR)$(LIBDIR)/libspline.so \
	  $(DESTDIR)$(LIBDIR)/libspline.so.0 $(DESTDIR)$(INCDIR)/spline.h \
	  $(DESTDIR)$(LIBDIR)/pkgconfig/$(LUALIB).pc \
	  $(DESTDIR)$(LIBDIR)/lib$(LUALIB).a $(DESTDIR)$(LIBDIR)/lib$(LUALIB).so \
	  $(DESTDIR)$(LIBDIR)/lib$(LUALIB).so.0 $(DESTDIR)$(INCDIR)/spline_lua.h \
	  $(DESTDIR)$(LUA_CMODDIR)/spline/core.so \
	  $(LUA_MODS:lua/spline/%=$(DESTDIR)$(LUA_MODDIR)/spline/%) \
	  $(CLI_MODS:lua/spline/cli/%=$(DESTDIR)$(LUA_MODDIR)/spline/cli/%) \
	  $(DRAW_MODS:lua/spline/draw/%=$(DESTDIR)$(LUA_MODDIR)/spline/draw/%) \
	  $(DESTDIR)$(BINDIR)/spline

clean:
	rm -rf $(B)
