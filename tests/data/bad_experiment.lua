-- a variant with an unknown tangent rule
return {
  data = { { 0, 0 }, { 1, 1 }, { 2, 0 } },
  variants = { { name = "fine" }, { name = "typo", tangents = "pchp" } },
}
