#!/bin/sh
# ensure-deps.sh PKG... -- make sure these Debian packages are installed.
# As root: installs the missing ones with apt-get. Otherwise: prints the
# exact command to run and fails.
missing=""
if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "ensure-deps: not a Debian system; make sure these are installed: $*"
  exit 0
fi
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
    || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" = 0 ]; then
  echo "ensure-deps: installing$missing"
  export DEBIAN_FRONTEND=noninteractive
  if ! { apt-get update -qq && apt-get install -y -qq $missing; } >/tmp/ensure-deps.log 2>&1; then
    tail -20 /tmp/ensure-deps.log
    echo "ensure-deps: apt-get failed (log: /tmp/ensure-deps.log)"
    exit 1
  fi
else
  echo "ensure-deps: missing packages:$missing"
  echo "run: sudo apt-get update && sudo apt-get install -y$missing"
  exit 1
fi
