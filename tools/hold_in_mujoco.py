#!/usr/bin/env python3
"""Does an exported grasp hold its object in MuJoCo?

Loads a scene written by `grasp-viz export mjcf` (src/export/mjcf.rs), starts from its keyframe
`grasp` (the planned joint values), squeezes: every actuator target moves SQUEEZE rad (or m) past
the plan in its closing direction (the scene's custom numeric `grasp_closing`), and lets the grasp
settle without gravity. Then, from that same settled state each time, it applies the object's
weight along each of the six axis directions of the object frame for DURATION seconds and reports
whether the object stays in the hand: the largest displacement of its body from the settled
position stays below THRESHOLD metres.

Needs `pip install mujoco` (4.x). Prints one line per direction, or JSON with --json; the exit
status is 0 whatever the outcome (1 only for a scene that cannot be loaded).

    python3 tools/hold_in_mujoco.py grasp.xml [--friction 0.5] [--squeeze 0.1] [--json]
"""

import argparse
import json
import sys

import mujoco
import numpy as np

DIRECTIONS = [
    ("+x", (1.0, 0.0, 0.0)),
    ("-x", (-1.0, 0.0, 0.0)),
    ("+y", (0.0, 1.0, 0.0)),
    ("-y", (0.0, -1.0, 0.0)),
    ("+z", (0.0, 0.0, 1.0)),
    ("-z", (0.0, 0.0, -1.0)),
]


def closing_directions(model):
    """The scene's `grasp_closing` (one value per actuator), zeros when it has none."""
    try:
        closing = np.array(model.numeric("grasp_closing").data, dtype=float)
    except KeyError:
        return np.zeros(model.nu)
    if closing.shape != (model.nu,):
        raise SystemExit(
            f"grasp_closing has {closing.size} values, the scene {model.nu} actuators"
        )
    return closing


def initial_penetration(model, data, obj):
    """Deepest hand-object overlap (m, >= 0) at the keyframe: the export's convex parts should
    leave the planned grasp free; a deep overlap means the decomposition is not faithful there."""
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, "grasp")
    mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)
    deepest = 0.0
    for i in range(data.ncon):
        c = data.contact[i]
        bodies = {model.geom_bodyid[c.geom1], model.geom_bodyid[c.geom2]}
        if obj in bodies:
            deepest = max(deepest, -float(c.dist))
    return deepest


def settle(model, data, squeeze, seconds):
    """Keyframe `grasp`, targets squeezed, `seconds` of simulation without gravity."""
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, "grasp")
    if key < 0:
        raise SystemExit("the scene has no keyframe `grasp`")
    mujoco.mj_resetDataKeyframe(model, data, key)
    target = data.ctrl + squeeze * closing_directions(model)
    limited = model.actuator_ctrllimited.astype(bool)
    low, high = model.actuator_ctrlrange[:, 0], model.actuator_ctrlrange[:, 1]
    target[limited] = np.clip(target[limited], low[limited], high[limited])
    data.ctrl[:] = target
    model.opt.gravity[:] = 0.0
    for _ in range(int(round(seconds / model.opt.timestep))):
        mujoco.mj_step(model, data)


def hold(model, data, obj, direction, g, seconds):
    """Largest displacement (m) of the object within `seconds` under gravity along `direction`."""
    start = data.xpos[obj].copy()
    model.opt.gravity[:] = g * np.asarray(direction)
    largest = 0.0
    for _ in range(int(round(seconds / model.opt.timestep))):
        mujoco.mj_step(model, data)
        largest = max(largest, float(np.linalg.norm(data.xpos[obj] - start)))
    return largest


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene", help="MJCF file from `grasp-viz export mjcf`")
    parser.add_argument("--friction", type=float, default=0.5,
                        help="sliding friction of every geom (default 0.5)")
    parser.add_argument("--squeeze", type=float, default=0.1,
                        help="target offset past the plan, rad or m (default 0.1)")
    parser.add_argument("--settle", type=float, default=1.0,
                        help="settling time without gravity, s (default 1)")
    parser.add_argument("--duration", type=float, default=2.0,
                        help="time under gravity per direction, s (default 2)")
    parser.add_argument("--threshold", type=float, default=0.01,
                        help="largest displacement that still counts as held, m (default 0.01)")
    parser.add_argument("--gravity", type=float, default=9.81, help="m/s^2 (default 9.81)")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args()

    try:
        model = mujoco.MjModel.from_xml_path(args.scene)
    except ValueError as e:
        print(f"{args.scene}: MuJoCo cannot load it: {e}", file=sys.stderr)
        return 1
    model.geom_friction[:, 0] = args.friction
    data = mujoco.MjData(model)
    obj = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "object")
    if obj < 0:
        print(f"{args.scene}: no body `object`", file=sys.stderr)
        return 1

    overlap = initial_penetration(model, data, obj)
    settle(model, data, args.squeeze, args.settle)
    settled_shift = float(np.linalg.norm(data.xpos[obj]))
    contacts = int(data.ncon)
    saved = [a.copy() for a in (data.qpos, data.qvel, data.act, data.qacc_warmstart)]

    results = []
    for name, direction in DIRECTIONS:
        for field, value in zip(("qpos", "qvel", "act", "qacc_warmstart"), saved):
            getattr(data, field)[:] = value
        mujoco.mj_forward(model, data)
        moved = hold(model, data, obj, direction, args.gravity, args.duration)
        results.append({"gravity": name, "max_displacement_m": moved,
                        "held": moved < args.threshold})

    report = {
        "scene": args.scene,
        "friction": args.friction,
        "squeeze": args.squeeze,
        "initial_penetration_m": overlap,
        "settled_shift_m": settled_shift,
        "contacts_after_settling": contacts,
        "directions": results,
        "holds": all(r["held"] for r in results),
    }
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print(f"{args.scene}: friction {args.friction}, squeeze {args.squeeze}; at the plan the "
              f"hand overlaps the object by {overlap * 1e3:.2f} mm; after settling the object "
              f"moved {settled_shift * 1e3:.2f} mm, {contacts} contacts")
        for r in results:
            verdict = "held" if r["held"] else "FELL"
            print(f"  gravity {r['gravity']}: {verdict} (moved {r['max_displacement_m'] * 1e3:.2f} mm)")
        print(f"  holds in all six directions: {report['holds']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
