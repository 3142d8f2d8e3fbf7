-- a scripted parameterisation that raises
return {
  data = { { 0, 0 }, { 1, 1 }, { 2, 0 } },
  variants = { { name = "raises", param = function() error("no lengths today") end } },
}
