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
  "lua >= 5.1, < 5.5",  -- 5.4; 5.3, 5.1 and LuaJIT through src/lua/lua_compat.h
}
-- The builtin backend compiles with LuaRocks' own CFLAGS and has no field
-- for more flags (defines and incdirs become -D and -I arguments): the
-- floating-point contract (no fused multiply-add; docs/c.md, "Determinism")
-- is in the sources themselves, src/core/spl_fp.h.
build = {
  type = "builtin",
  modules = {
    ["spline.core"] = {
      sources = {
        "src/lua/lua_array.c",
        "src/lua/lua_edit.c",
        "src/lua/lua_geom.c",
        "src/lua/lua_host.c",
        "src/lua/lua_module.c",
        "src/lua/lua_object.c",
        "src/lua/lua_opts.c",
        "src/lua/lua_rail.c",
        "src/lua/lua_bezier.c",
        "src/lua/lua_recipe.c",
        "src/lua/lua_smooth.c",
        "src/lua/lua_sweep.c",
        "src/lua/lua_util.c",
        "src/lua/lua_rot.c",
        "src/lua/lua_quat.c",
        "src/core/spl_attach.c",
        "src/core/spl_band.c",
        "src/core/spl_blend.c",
        "src/core/spl_block.c",
        "src/core/spl_bounds.c",
        "src/core/spl_bvh.c",
        "src/core/spl_c2.c",
        "src/core/spl_cross.c",
        "src/core/spl_edit.c",
        "src/core/spl_eval.c",
        "src/core/spl_eval_random.c",
        "src/core/spl_eval_simd.c",
        "src/core/spl_frames.c",
        "src/core/spl_index.c",
        "src/core/spl_kinds.c",
        "src/core/spl_knots.c",
        "src/core/spl_length.c",
        "src/core/spl_minimize.c",
        "src/core/spl_poly.c",
        "src/core/spl_pool.c",
        "src/core/spl_ribbon.c",
        "src/core/spl_sweep.c",
        "src/core/spl_rules.c",
        "src/core/spl_segment.c",
        "src/core/spl_smooth.c",
        "src/core/spl_solve.c",
        "src/core/spl_status.c",
        "src/core/spl_tess.c",
        "src/core/spl_bezier.c",
        "src/core/spl_tridiag.c",
        "src/core/spl_yx.c",
        "src/core/spl_energy.c",
        "src/core/spl_curvmax.c",
        "src/core/spl_quat.c",
        "src/core/spl_rot.c",
        "src/core/spl_rot_c2.c",
        "src/core/spl_rot_squad.c",
        "src/core/spl_keys.c",
        "src/core/spl_keys_eval.c",
        "src/core/spl_keys_split.c",
        "src/lua/lua_keys.c",
        "src/core/spl_detmath.c",
      },
      incdirs = { "src/core", "src/lua" },
      libraries = { "m" },
    },
    spline = "lua/spline/init.lua",
    ["spline.blame"] = "lua/spline/blame.lua",
    ["spline.build"] = "lua/spline/build.lua",
    ["spline.edit"] = "lua/spline/edit.lua",
    ["spline.ffi"] = "lua/spline/ffi.lua",
    ["spline.frames"] = "lua/spline/frames.lua",
    ["spline.presets"] = "lua/spline/presets.lua",
    ["spline.recipe"] = "lua/spline/recipe.lua",
    ["spline.rotations"] = "lua/spline/rotations.lua",
    ["spline.smooth"] = "lua/spline/smooth.lua",
    ["spline.svgpath"] = "lua/spline/svgpath.lua",
    ["spline.godot"] = "lua/spline/godot.lua",
    ["spline.profile"] = "lua/spline/profile.lua",
    ["spline.sweep"] = "lua/spline/sweep.lua",
    ["spline.by_length"] = "lua/spline/by_length.lua",
    ["spline.util"] = "lua/spline/util.lua",
    ["spline.keys"] = "lua/spline/keys.lua",
    ["spline.keys_ffi"] = "lua/spline/keys_ffi.lua",
    ["spline.keys_text"] = "lua/spline/keys_text.lua",
    ["spline.draw.graph"] = "lua/spline/draw/graph.lua",
    ["spline.draw.svg"] = "lua/spline/draw/svg.lua",
    ["spline.draw.keys"] = "lua/spline/draw/keys.lua",
    ["spline.cli.args"] = "lua/spline/cli/args.lua",
    ["spline.cli.commands"] = "lua/spline/cli/commands.lua",
    ["spline.cli.convert"] = "lua/spline/cli/convert.lua",
    ["spline.cli.mesh"] = "lua/spline/cli/mesh.lua",
    ["spline.cli.data"] = "lua/spline/cli/data.lua",
    ["spline.cli.fail"] = "lua/spline/cli/fail.lua",
    ["spline.cli.fitopts"] = "lua/spline/cli/fitopts.lua",
    ["spline.cli.keys"] = "lua/spline/cli/keys.lua",
    ["spline.cli.main"] = "lua/spline/cli/main.lua",
    ["spline.cli.metrics"] = "lua/spline/cli/metrics.lua",
    ["spline.cli.report"] = "lua/spline/cli/report.lua",
    ["spline.cli.tiled"] = "lua/spline/cli/tiled.lua",
    ["spline.cli.smoothing"] = "lua/spline/cli/smoothing.lua",
  },
  install = {
    bin = { spline = "bin/spline" },  -- the command (docs/cli.md)
  },
}
test_dependencies = { "busted" }
test = { type = "busted" }
