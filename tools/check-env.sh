#!/bin/sh
# check-env.sh MAKE LUA -- the README's way to run one's own script from the
# checkout: eval "$(make -s env)", then LUA requires the module from any
# directory.
MAKE=${1:-make}
LUA=${2:-lua5.4}
eval "$($MAKE -s --no-print-directory env)" || exit 1
cd /tmp && $LUA -e 'local s = require("spline").fit({ { 0, 0 }, { 1, 1 } })
                    assert(#s == 2)' || exit 1
echo "env: 1 passed, 0 failed"
