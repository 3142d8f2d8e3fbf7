-- yx.lua: the ordinary interpolant y(x) of measured data, with the end
-- condition and the behaviour outside the data chosen per use.
local spline = require "spline"

-- Hourly temperatures, with two readings missing.
local hours = { 0, 1, 2, 3, 5, 6, 7, 9, 10 }
local temps = { 11.2, 10.6, 10.1, 9.9, 11.8, 13.9, 15.6, 18.0, 18.4 }

local natural = spline.fit(temps, { knots = hours })
local nak = spline.fit(temps, { knots = hours, ends = "notaknot" })
local flat = spline.fit(temps, { knots = hours, extrapolate = "clamp" })

print(("%5s %9s %9s %9s %9s"):format("hour", "natural", "notaknot",
      "slope", "clamped"))
for x = -1, 11, 1 do
  print(("%5.1f %9.3f %9.3f %9.3f %9.3f"):format(x, natural:eval(x),
        nak:eval(x), natural:deriv(x), flat:eval(x)))
end
print(("\nestimates for the missing hours: 4h %.2f, 8h %.2f (notaknot)")
      :format(nak:eval(4), nak:eval(8)))
