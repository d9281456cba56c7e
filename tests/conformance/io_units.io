# A gripper on its own I/O unit, a spare unit that starts disabled, and a lamp on no unit.
[[signal]]
name = "doGrip"
type = "do"

[[signal]]
name = "diGripped"
type = "di"

[[signal]]
name = "doLamp"
type = "do"

[[unit]]
name = "Gripper"
signals = ["doGrip", "diGripped"]

[[unit]]
name = "Spare"
enabled = false
