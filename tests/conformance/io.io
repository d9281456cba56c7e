# Signals of the I/O test cell; the default signals (di1, do1, gi1, ...) stay available.
[[signal]]
name = "diPartPresent"
type = "di"

[[signal]]
name = "gi1"
type = "gi"
bits = 4
initial = 9

[[stimulus]]
t_s = 2.0
signal = "diPartPresent"
value = 1

[[stimulus]]
t_s = 4.25
signal = "di1"
value = 1
