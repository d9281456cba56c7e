# One pressure sensor with a single stimulus.
[[signal]]
name = "aiPressure"
type = "ai"

[[stimulus]]
t_s = 0.5
signal = "aiPressure"
value = 2.5
