//! Robot models: a URDF chain plus the controller sidecar TOML (limits, TCP speed, analytic IK parameters) (issue 3).
