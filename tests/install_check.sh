#!/bin/sh
# install_check.sh MAKE LUA -- install into a staging tree, then build a C
# program against the installed library through pkg-config, compile the
# header as C++, require the installed Lua module, run the installed
# `spline` command, and build and run a C host against the installed host
# library (spline-lua5.4).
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
# a C host through pkg-config spline-lua5.4: the installed header and host
# library, dynamic, running the embedding example on the installed module's
# Lua half (the staged tree stands in for /usr, so Lua's own headers, which
# the sysroot would look for there too, are linked in for the build)
ln -s /usr/include/lua5.4 "$stage/usr/include/lua5.4"
flags=$(pkg-config --cflags --libs spline-lua5.4)
cc -std=c99 -Wall -Wextra -pedantic examples/embed/host.c $flags -lm \
  -o build/installed_host
printf '#include "spline_lua.h"\n#include "lauxlib.h"\nint main () { lua_State *L = luaL_newstate(); int r = spline_lua_tospline(L, 1) != NULL; lua_close(L); return r; }\n' \
  > build/host_header_check.cpp
c++ -std=c++11 -Wall -Wextra -pedantic build/host_header_check.cpp $flags \
  -o build/host_header_check
LD_LIBRARY_PATH="$stage/usr/lib" ./build/host_header_check
rm "$stage/usr/include/lua5.4"
LD_LIBRARY_PATH="$stage/usr/lib" ./build/installed_host \
  examples/embed/level.lua "$stage/usr/share/lua/5.4" >/dev/null
readelf -d build/installed_host | grep -q "NEEDED.*libspline-lua5.4.so.0" \
  || { echo "the host is not linked against libspline-lua5.4.so"; exit 1; }
$MAKE --no-print-directory -s uninstall DESTDIR="$stage" PREFIX=/usr
left=$(find "$stage" -type f | wc -l)
[ "$left" -eq 0 ] || { echo "uninstall left $left files"; exit 1; }
echo "install: 1 passed, 0 failed"
