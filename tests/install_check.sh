#!/bin/sh
# install_check.sh MAKE LUA -- install into a staging tree, then build a C
# program against the installed library through pkg-config, compile the
# header as C++, require the installed Lua module, and run the installed
# `spline` command.
set -e
MAKE=${1:-make}
LUA=${2:-lua5.4}
stage=$(pwd)/build/stage
rm -rf "$stage"
$MAKE --no-print-directory -s install DESTDIR="$stage" PREFIX=/usr >/dev/null
export PKG_CONFIG_PATH="$stage/usr/lib/pkgconfig"
export PKG_CONFIG_SYSROOT_DIR="$stage"
flags=$(pkg-config --cflags --libs spline)
cc -std=c99 -Wall -Wextra -pedantic examples/quickstart.c $flags -lm \
  -o build/installed_quickstart
LD_LIBRARY_PATH="$stage/usr/lib" ./build/installed_quickstart >/dev/null
printf '#include "spline.h"\nint main () { spl_fit_opts o = spl_fit_opts_default(); return (int)o.rule; }\n' \
  > build/header_check.cpp
c++ -std=c++11 -Wall -Wextra -pedantic $(pkg-config --cflags spline) \
  build/header_check.cpp $(pkg-config --libs spline) -o build/header_check
LD_LIBRARY_PATH="$stage/usr/lib" ./build/header_check
(cd /tmp && LUA_PATH="$stage/usr/share/lua/5.4/?.lua;$stage/usr/share/lua/5.4/?/init.lua" \
  LUA_CPATH="$stage/usr/lib/lua/5.4/?.so" \
  $LUA -e 'local s = require("spline").fit({{0,0},{1,1},{2,0}}, {ends = "bessel"})
           assert(#s == 3 and s:length() > 2)')
(cd /tmp && LUA_PATH="$stage/usr/share/lua/5.4/?.lua;$stage/usr/share/lua/5.4/?/init.lua" \
  LUA_CPATH="$stage/usr/lib/lua/5.4/?.so" \
  "$stage/usr/bin/spline" metrics "$OLDPWD/tests/data/points.csv") \
  | grep -q "^energy " || { echo "the installed spline command did not run"; exit 1; }
$MAKE --no-print-directory -s uninstall DESTDIR="$stage" PREFIX=/usr
left=$(find "$stage" -type f | wc -l)
[ "$left" -eq 0 ] || { echo "uninstall left $left files"; exit 1; }
echo "install: 1 passed, 0 failed"
