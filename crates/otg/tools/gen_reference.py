#!/usr/bin/env python3
"""Generates reference durations with the original ruckig library (PyPI package `ruckig`).

Usage (in a scratch virtual environment, never committed):
    python3 -m venv /tmp/venv-ruckig && /tmp/venv-ruckig/bin/pip install ruckig
    /tmp/venv-ruckig/bin/python crates/otg/tools/gen_reference.py > crates/otg/tests/data/ruckig_reference.jsonl

Each output line holds one problem in the `rapidvc otg` input format plus ruckig's duration and
independent minimum durations. Inputs are rounded to six decimals so that the JSON text is exact.
Problems that ruckig rejects are not written.
"""

import json
import math
import random
import sys

from ruckig import ControlInterface, DurationDiscretization, InputParameter, Result, Ruckig, RuckigError, Synchronization, Trajectory

SYNC = {
    "time": Synchronization.Time,
    "phase": Synchronization.Phase,
    "none": Synchronization.No,
    "time_if_necessary": Synchronization.TimeIfNecessary,
}


def r6(x):
    return round(x, 6)


def make_case(rng, category, dofs, sync):
    case = {"category": category, "synchronization": sync}
    keys = ["current_position", "current_velocity", "current_acceleration", "target_position",
            "target_velocity", "target_acceleration", "max_velocity", "max_acceleration", "max_jerk"]
    for k in keys:
        case[k] = []
    asym = category == "asymmetric"
    if asym:
        case["min_velocity"] = []
        case["min_acceleration"] = []
    for _ in range(dofs):
        vmax = r6(rng.uniform(0.2, 4.0))
        amax = r6(rng.uniform(0.2, 8.0))
        jmax = r6(rng.uniform(0.5, 40.0))
        vmin = -vmax
        amin = -amax
        if asym:
            vmin = r6(-rng.uniform(0.2, 4.0))
            amin = r6(-rng.uniform(0.2, 8.0))
            case["min_velocity"].append(vmin)
            case["min_acceleration"].append(amin)
        p0 = r6(rng.uniform(-4.0, 4.0))
        pf = r6(rng.uniform(-4.0, 4.0))
        if rng.random() < 0.1:
            pf = p0
        v0 = v0f = a0 = af = 0.0
        if category in ("arbitrary", "asymmetric", "target_state"):
            if category != "target_state":
                v0 = r6(rng.uniform(vmin, vmax) * 0.9)
                a0 = r6(rng.uniform(amin, amax) * 0.9)
            v0f = r6(rng.uniform(vmin, vmax) * 0.9)
            af = r6(rng.uniform(amin, amax) * 0.5) if rng.random() < 0.7 else 0.0
        if category == "second_order":
            jmax = math.inf
            v0 = r6(rng.uniform(vmin, vmax) * 0.9) if rng.random() < 0.5 else 0.0
            v0f = r6(rng.uniform(vmin, vmax) * 0.9) if rng.random() < 0.5 else 0.0
        for k, v in zip(keys, [p0, v0, a0, pf, v0f, af, vmax, amax, jmax]):
            case[k].append(v)
    return case


def solve(case):
    dofs = len(case["max_velocity"])
    inp = InputParameter(dofs)
    for k in ["current_position", "current_velocity", "current_acceleration", "target_position",
              "target_velocity", "target_acceleration", "max_velocity", "max_acceleration", "max_jerk",
              "min_velocity", "min_acceleration"]:
        if k in case:
            setattr(inp, k, case[k])
    if case.get("control_interface") == "velocity":
        inp.control_interface = ControlInterface.Velocity
    inp.synchronization = SYNC[case["synchronization"]]
    if "minimum_duration" in case:
        inp.minimum_duration = case["minimum_duration"]
    delta_time = case.get("delta_time")
    if delta_time is not None:
        inp.duration_discretization = DurationDiscretization.Discrete
        otg = Ruckig(dofs, delta_time)
    else:
        otg = Ruckig(dofs)
    traj = Trajectory(dofs)
    try:
        result = otg.calculate(inp, traj)
    except (RuntimeError, RuckigError):
        return None
    if result != Result.Working:
        return None
    return traj.duration, list(traj.independent_min_durations)


def main():
    rng = random.Random(20210712)
    plan = [
        ("rest_to_rest", 1500),
        ("arbitrary", 2400),
        ("minimum_duration", 400),
        ("discrete", 400),
        ("target_state", 800),
        ("asymmetric", 800),
        ("second_order", 500),
        ("velocity", 400),
    ]
    written = 0
    for category, count in plan:
        made = 0
        while made < count:
            dofs = rng.randint(1, 7)
            sync = rng.choice(list(SYNC))
            base = "arbitrary" if category in ("velocity", "minimum_duration", "discrete") else category
            case = make_case(rng, base, dofs, sync)
            case["category"] = category
            if category == "velocity":
                case["control_interface"] = "velocity"
            if category == "minimum_duration":
                case["minimum_duration"] = r6(rng.uniform(0.0, 12.0))
            if category == "discrete":
                case["delta_time"] = rng.choice([0.001, 0.004, 0.01, 0.05])
            res = solve(case)
            if res is None:
                continue
            case["duration"], case["independent_min_durations"] = res
            # JSON has no infinity; the max_jerk entries of second-order cases are written as null.
            case["max_jerk"] = [None if math.isinf(j) else j for j in case["max_jerk"]]
            sys.stdout.write(json.dumps(case, separators=(",", ":")) + "\n")
            made += 1
            written += 1
    print(f"wrote {written} cases", file=sys.stderr)


if __name__ == "__main__":
    main()
