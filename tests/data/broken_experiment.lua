-- a syntax error on line 3
return {
  data = { { 0, 0 }, { 1, 1 } ,,
}
