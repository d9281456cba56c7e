//! Motion planning: MoveAbsJ/MoveJ/MoveL/MoveC, zones and the speed law on top of `otg` (issue 6).
