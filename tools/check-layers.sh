#!/bin/sh
# check-layers.sh LAYERS OBJ... -- every dependency between the objects (an
# undefined symbol of one that another defines, read with nm) must run
# down the layers that LAYERS declares; none may run sideways or up, and
# none may close a cycle. Prints each offending dependency with the
# symbols behind it, then "layers: N passed, M failed" (with LAYERS_PART
# set, "layers (PART): ...", naming the part of src/LAYERS checked).
layers=$1
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for o in "$@"; do
  b=$(basename "$o" .o)
  nm --defined-only -g "$o" | awk -v f="$b" 'NF == 3 { print $3, f }' \
    >>"$tmp/defs"
  nm -u "$o" | awk -v f="$b" '{ print $NF, f }' >>"$tmp/uses"
done
awk -v layers="$layers" -v verbose="${VERBOSE:-}" -v part="${LAYERS_PART:+ ($LAYERS_PART)}" '
  BEGIN {
    while ((getline line < layers) > 0) {
      if (line ~ /^#/ || line !~ /:/) continue
      split(line, half, ":")
      split(half[1], head, " ")
      n = split(half[2], objs, " ")
      for (i = 1; i <= n; i++) layer[objs[i]] = head[1] + 0
    }
  }
  FILENAME ~ /defs$/ { def[$1] = $2; next }
  {
    sym = $1; user = $2
    if (!(sym in def)) next            # libc, libm, Lua
    dep = def[sym]
    if (dep == user) next
    key = user " -> " dep
    if (!(key in why)) { edges[++ne] = key; from[ne] = user; to[ne] = dep }
    why[key] = why[key] " " sym
  }
  END {
    bad = 0
    if (verbose) for (i = 1; i <= ne; i++) print "  " edges[i] ":" why[edges[i]]
    for (i = 1; i <= ne; i++) {
      u = from[i]; d = to[i]
      if (!(u in layer)) { printf "layers: %s is in no layer\n", u; bad++; layer[u] = -1 }
      if (!(d in layer)) { printf "layers: %s is in no layer\n", d; bad++; layer[d] = -1 }
      if (layer[d] >= layer[u]) {
        printf "layers: %s (layer %d) uses %s (layer %d):%s\n", u, layer[u], d,
               layer[d], why[edges[i]]
        bad++
      }
      adj[u] = adj[u] " " d
    }
    # cycles, by depth-first search (also within a layer)
    for (i = 1; i <= ne; i++) {
      start = from[i]
      if (state[start] == "") visit(start)
    }
    printf "layers%s: %d passed, %d failed\n", part, bad + cycles ? 0 : 1, bad + cycles ? 1 : 0
    exit (bad + cycles) ? 1 : 0
  }
  function visit(v,    k, m, nb, w) {
    state[v] = "open"
    m = split(adj[v], nb, " ")
    for (k = 1; k <= m; k++) {
      w = nb[k]
      if (state[w] == "open") { printf "layers: a cycle through %s and %s\n", v, w; cycles++ }
      else if (state[w] == "") visit(w)
    }
    state[v] = "done"
  }
' "$tmp/defs" "$tmp/uses"
