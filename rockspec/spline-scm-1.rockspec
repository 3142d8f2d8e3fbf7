-- The development rockspec. Builds offline with the builtin backend:
--   luarocks --lua-version 5.4 make rockspec/spline-scm-1.rockspec
rockspec_format = "3.0"
package = "spline"
version = "scm-1"
source = {
  url = "git+file://./",
}
description = {
  summary = "Piecewise cubic Hermite (Ferguson) splines: a C core for Lua",
  detailed = [[
    Fits C2 cubic splines of any dimension through points, with uniform,
    chord, centripetal, power or scripted parameterisations, and natural,
    clamped, second-derivative, not-a-knot, periodic, anticyclic or scripted
    end conditions. Evaluation of the point and its derivatives at C speed.
  ]],
  license = "MIT",
}
dependencies = {
  "lua >= 5.1, < 5.5",  -- 5.4; 5.3, 5.1 and LuaJIT through src/lua_compat.h
}
build = {
  type = "builtin",
  modules = {
    ["spline.core"] = {
      sources = {
        "src/lua_array.c",
        "src/lua_edit.c",
        "src/lua_geom.c",
        "src/lua_host.c",
        "src/lua_module.c",
        "src/lua_object.c",
        "src/lua_opts.c",
        "src/lua_rail.c",
        "src/lua_recipe.c",
        "src/lua_smooth.c",
        "src/lua_util.c",
        "src/spl_attach.c",
        "src/spl_band.c",
        "src/spl_blend.c",
        "src/spl_block.c",
        "src/spl_bounds.c",
        "src/spl_bvh.c",
        "src/spl_c2.c",
        "src/spl_edit.c",
        "src/spl_eval.c",
        "src/spl_frames.c",
        "src/spl_index.c",
        "src/spl_kinds.c",
        "src/spl_knots.c",
        "src/spl_length.c",
        "src/spl_poly.c",
        "src/spl_ribbon.c",
        "src/spl_rules.c",
        "src/spl_segment.c",
        "src/spl_smooth.c",
        "src/spl_solve.c",
        "src/spl_status.c",
        "src/spl_tess.c",
        "src/spl_tridiag.c",
        "src/spl_yx.c",
        "src/spl_energy.c",
        "src/spl_curvmax.c",
      },
      incdirs = { "src" },
      libraries = { "m" },
    },
    spline = "lua/spline/init.lua",
    ["spline.blame"] = "lua/spline/blame.lua",
    ["spline.edit"] = "lua/spline/edit.lua",
    ["spline.ffi"] = "lua/spline/ffi.lua",
    ["spline.frames"] = "lua/spline/frames.lua",
    ["spline.presets"] = "lua/spline/presets.lua",
    ["spline.recipe"] = "lua/spline/recipe.lua",
    ["spline.smooth"] = "lua/spline/smooth.lua",
    ["spline.view"] = "lua/spline/view.lua",
    ["spline.graph"] = "lua/spline/graph.lua",
    ["spline.svg"] = "lua/spline/svg.lua",
    ["spline.cli.args"] = "lua/spline/cli/args.lua",
    ["spline.cli.commands"] = "lua/spline/cli/commands.lua",
    ["spline.cli.data"] = "lua/spline/cli/data.lua",
    ["spline.cli.fail"] = "lua/spline/cli/fail.lua",
    ["spline.cli.fitopts"] = "lua/spline/cli/fitopts.lua",
    ["spline.cli.main"] = "lua/spline/cli/main.lua",
    ["spline.cli.metrics"] = "lua/spline/cli/metrics.lua",
    ["spline.cli.report"] = "lua/spline/cli/report.lua",
  },
  install = {
    bin = { spline = "bin/spline" },  -- the command (docs/cli.md)
  },
}
test_dependencies = { "busted" }
test = { type = "busted" }
