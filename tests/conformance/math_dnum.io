# A 32-bit group input at its highest value.
[[signal]]
name = "gi32"
type = "gi"
bits = 32
initial = 4294967295
