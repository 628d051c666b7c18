#!/usr/bin/env python3
"""Do planned grasps hold their objects in MuJoCo?

For every result file (`grasp-viz plan ... --out RESULT.json`, or one written by hand) the tool
exports the grasp with `grasp-viz export mjcf RESULT.json SCENE.xml` (src/judge/export/mjcf.rs: the
hand's base fixed at the planned pose, position actuators at the planned joints, the object a
free body colliding by convex tiles of its exact surface) and runs the test:

1. start from the scene's keyframe `grasp` (the planned joint values) and report the deepest
   hand-object overlap there (a faithful export of a collision-free grasp has almost none);
2. squeeze: every actuator target moves SQUEEZE rad (or m) past the plan in its closing
   direction (the scene's custom numeric `grasp_closing`: +1, -1, or 0 for a DOF that closes
   nothing), clipped to the control range, and the grasp settles for SETTLE s without gravity;
3. from that settled state each time, apply the object's weight along each of +x, -x, +y, -y,
   +z, -z of the object frame for DURATION s: the object is held when its centre moves less
   than THRESHOLD m from the settled position during that time.

The physics is the exported scene's, unchanged but for the friction of every geom (--friction)
and the direction of gravity: no welds, no forces on the object but gravity and the contacts.
The actuator gains (kp 50 N m/rad, so a 0.1 rad squeeze commands 5 N m, clamped to the URDF
effort) and the contact parameters (condim 3, elliptic cones, impratio 10, solref 0.004 1, solimp
0.95 0.99 0.001, time step 1 ms) are chosen and explained in src/judge/export/mjcf.rs.

It prints per result the links in contact after settling with their normal force, a table
(direction, held or dropped, largest displacement, drift over the last second) and the line
"held in k of 6", then a summary; --json FILE writes the same as JSON. Anything MuJoCo prints
while loading the scene, and its warning counters after the run, are reported (none expected).
A scene file (.xml) from `grasp-viz export mjcf` may be given instead of a result file. Exit
status: 0 when every input was simulated (whatever the verdicts), 1 when some could not be
exported or loaded.

Needs `pip install mujoco` (4.x) and the grasp-viz binary (`cargo build --release`).

    python3 tools/hold_in_mujoco.py RESULT.json... [--friction 0.5] [--squeeze 0.1] [--json OUT]

With --batch DIR (a folder of `grasp-viz batch`), every `*.result.json` in it is simulated
(--jobs at once), its verdict written beside it as `<run>.physics.json` (held of 6, the largest
displacement, the directions, the protocol; a verdict newer than its result is kept unless
--force), and `grasp-viz summarize DIR --out DIR` run so that
`summary.csv` and `summary.md` carry the columns `mujoco_held` and `mujoco_displacement_mm`.

    python3 tools/hold_in_mujoco.py --batch DIR [--jobs 2]
"""

import argparse
import multiprocessing
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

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

REPO = Path(__file__).resolve().parent.parent


def default_binary():
    """$GRASP_VIZ, else the release build of this checkout, else `grasp-viz` on PATH."""
    if os.environ.get("GRASP_VIZ"):
        return os.environ["GRASP_VIZ"]
    built = REPO / "target" / "release" / "grasp-viz"
    if built.is_file():
        return str(built)
    return shutil.which("grasp-viz") or str(built)


def export(binary, result, out, args):
    """Runs `grasp-viz export mjcf`; returns None or the error message."""
    command = [binary, "export", "mjcf", str(result), str(out), "--friction", str(args.friction)]
    if args.density is not None:
        command += ["--density", str(args.density)]
    try:
        run = subprocess.run(command, capture_output=True, text=True, check=False)
    except OSError as e:
        return f"cannot run {binary}: {e} (build it with `cargo build --release` or give --binary)"
    if run.returncode != 0:
        return f"`{' '.join(command)}` failed ({run.returncode}): {run.stderr.strip()}"
    return None


def closing_directions(model):
    """The scene's `grasp_closing` (one value per actuator), zeros when it has none."""
    try:
        closing = np.array(model.numeric("grasp_closing").data, dtype=float)
    except KeyError:
        return np.zeros(model.nu)
    if closing.shape != (model.nu,):
        raise ValueError(f"grasp_closing has {closing.size} values, the scene {model.nu} actuators")
    return closing


def object_contacts(model, data, obj):
    """The contacts between the object and the hand: (hand body name, penetration m, normal
    force N) each."""
    found = []
    force = np.zeros(6)
    for i in range(data.ncon):
        c = data.contact[i]
        b1, b2 = model.geom_bodyid[c.geom1], model.geom_bodyid[c.geom2]
        if obj not in (b1, b2) or b1 == b2:
            continue
        other = b2 if b1 == obj else b1
        mujoco.mj_contactForce(model, data, i, force)
        found.append((model.body(other).name, max(0.0, -float(c.dist)), float(force[0])))
    return found


def reset_to_grasp(model, data):
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, "grasp")
    if key < 0:
        raise ValueError("the scene has no keyframe `grasp`")
    mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)


def squeezed_targets(model, data, squeeze):
    """The keyframe's actuator targets moved `squeeze` in the closing directions, clipped."""
    target = data.ctrl + squeeze * closing_directions(model)
    limited = model.actuator_ctrllimited.astype(bool)
    low, high = model.actuator_ctrlrange[:, 0], model.actuator_ctrlrange[:, 1]
    target[limited] = np.clip(target[limited], low[limited], high[limited])
    return target


def steps(model, seconds):
    return int(round(seconds / model.opt.timestep))


def hold(model, data, obj, direction, g, seconds):
    """Under gravity along `direction` for `seconds`: the largest displacement (m) of the object
    from where it started, and how far it moved during the last second (its drift, m)."""
    start = data.xpos[obj].copy()
    model.opt.gravity[:] = g * np.asarray(direction)
    largest = 0.0
    n = steps(model, seconds)
    last_second = max(0, n - steps(model, 1.0))
    mark = start
    for i in range(n):
        if i == last_second:
            mark = data.xpos[obj].copy()
        mujoco.mj_step(model, data)
        largest = max(largest, float(np.linalg.norm(data.xpos[obj] - start)))
    return largest, float(np.linalg.norm(data.xpos[obj] - mark))


def load(scene):
    """The model of `scene`, and whatever MuJoCo (or its Qhull) printed while compiling it."""
    with tempfile.TemporaryFile(mode="w+b") as capture:
        sys.stdout.flush()
        sys.stderr.flush()
        saved = os.dup(1), os.dup(2)
        os.dup2(capture.fileno(), 1)
        os.dup2(capture.fileno(), 2)
        try:
            model = mujoco.MjModel.from_xml_path(str(scene))
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])
        capture.seek(0)
        printed = capture.read().decode(errors="replace").strip()
    return model, printed


def warnings_raised(data):
    """MuJoCo's warning counters that are not zero, by name."""
    return {mujoco.mjtWarning(i).name: int(w.number)
            for i, w in enumerate(data.warning) if w.number}


def simulate(scene, args):
    """The test of one exported scene (see the module documentation), as a dict."""
    began = time.perf_counter()
    model, printed = load(scene)
    load_s = time.perf_counter() - began
    model.geom_friction[:, 0] = args.friction
    data = mujoco.MjData(model)
    obj = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "object")
    if obj < 0:
        raise ValueError("the scene has no body `object`")
    object_geoms = int(np.sum((model.geom_bodyid == obj) & (model.geom_contype != 0)))

    reset_to_grasp(model, data)
    at_plan = object_contacts(model, data, obj)
    overlap = max((depth for _, depth, _ in at_plan), default=0.0)

    simulated = 0.0
    began = time.perf_counter()
    data.ctrl[:] = squeezed_targets(model, data, args.squeeze)
    model.opt.gravity[:] = 0.0
    deepest = 0.0
    for _ in range(steps(model, args.settle)):
        mujoco.mj_step(model, data)
        deepest = max([deepest] + [d for _, d, _ in object_contacts(model, data, obj)])
    simulated += args.settle
    settled_shift = float(np.linalg.norm(data.xpos[obj]))
    settled = object_contacts(model, data, obj)
    warnings = warnings_raised(data)
    saved = [a.copy() for a in (data.qpos, data.qvel, data.act, data.ctrl, data.qacc_warmstart)]

    directions = []
    for name, direction in DIRECTIONS:
        for field, value in zip(("qpos", "qvel", "act", "ctrl", "qacc_warmstart"), saved):
            getattr(data, field)[:] = value
        data.time = 0.0
        mujoco.mj_forward(model, data)
        moved, drift = hold(model, data, obj, direction, args.gravity, args.duration)
        simulated += args.duration
        warnings.update(warnings_raised(data))
        directions.append({"gravity": name, "held": moved < args.threshold,
                           "max_displacement_m": moved, "last_second_drift_m": drift})
    wall = time.perf_counter() - began

    links = {}
    for body, _, normal in settled:
        links[body] = links.get(body, 0.0) + normal
    return {
        "scene": str(scene),
        "printed_at_load": printed,
        "mujoco_warnings": warnings,
        "object_geoms": object_geoms,
        "load_s": load_s,
        "simulated_s_per_wall_s": simulated / wall,
        "object_mass_kg": float(model.body_mass[obj]),
        "overlap_at_plan_m": overlap,
        "deepest_while_settling_m": deepest,
        "settled_shift_m": settled_shift,
        "contacts_after_settling": len(settled),
        "normal_force_by_link_n": links,
        "directions": directions,
        "held": sum(d["held"] for d in directions),
    }


def print_result(name, r):
    print(f"{name}")
    print(f"  scene: {r['object_geoms']} object geoms, mass {r['object_mass_kg']:.3f} kg, "
          f"load {r['load_s']:.2f} s, {r['simulated_s_per_wall_s']:.2f} simulated s per wall s")
    if r["printed_at_load"]:
        print(f"  MuJoCo printed while loading: {r['printed_at_load']}")
    if r["mujoco_warnings"]:
        print(f"  MuJoCo warnings: {r['mujoco_warnings']}")
    print(f"  at the plan the hand overlaps the object by {r['overlap_at_plan_m'] * 1e3:.3f} mm; "
          f"squeezed and settled: moved {r['settled_shift_m'] * 1e3:.2f} mm, "
          f"{r['contacts_after_settling']} contacts, deepest {r['deepest_while_settling_m'] * 1e3:.2f} mm")
    forces = ", ".join(f"{k} {v:.1f} N" for k, v in sorted(r["normal_force_by_link_n"].items()))
    print(f"  links in contact after settling (normal force): {forces or 'none'}")
    print("  gravity  verdict  displacement  last-second drift")
    for d in r["directions"]:
        verdict = "held" if d["held"] else "dropped"
        print(f"  {d['gravity']:<7}  {verdict:<7}  {d['max_displacement_m'] * 1e3:9.2f} mm  "
              f"{d['last_second_drift_m'] * 1e3:12.3f} mm")
    print(f"  held in {r['held']} of 6")


def write_whole(path, text):
    """Writes `text` to `path` through a temporary file and a rename."""
    partial = path.with_name(path.name + ".tmp")
    partial.write_text(text)
    os.replace(partial, path)


def simulate_one(job):
    """One batch run: export, simulate, write `<run>.physics.json`; (run, held) or (run, error)."""
    result, folder, args = job
    run = result.name[: -len(".result.json")]
    scene = Path(folder) / f"{run}.xml"
    error = export(args.binary, result, scene, args)
    if error:
        return run, None, error
    try:
        r = simulate(scene, args)
    except ValueError as e:
        return run, None, f"MuJoCo cannot use {scene}: {e}"
    physics = {
        "held": r["held"],
        "max_displacement_m": max(d["max_displacement_m"] for d in r["directions"]),
        "settled_shift_m": r["settled_shift_m"],
        "overlap_at_plan_m": r["overlap_at_plan_m"],
        "directions": r["directions"],
        "protocol": protocol(args),
    }
    write_whole(result.with_name(f"{run}.physics.json"), json.dumps(physics, indent=2) + "\n")
    return run, r["held"], None


def protocol(args):
    return {key: getattr(args, key) for key in
            ("friction", "density", "squeeze", "settle", "duration", "threshold", "gravity")}


def run_batch(args):
    """--batch: every result of the folder simulated, the verdicts beside them, the summary
    rewritten with them."""
    folder = Path(args.batch)
    results = sorted(folder.glob("*.result.json"))
    if not results:
        print(f"{folder}: no *.result.json (plan with `grasp-viz batch ... --out {folder}`)",
              file=sys.stderr)
        return 1
    scratch = Path(tempfile.mkdtemp(prefix="hold_in_mujoco_"))
    failed = 0
    try:
        # A verdict newer than its result is kept (resume), unless --force.
        def done(r):
            physics = r.with_name(r.name[: -len(".result.json")] + ".physics.json")
            return physics.is_file() and physics.stat().st_mtime >= r.stat().st_mtime
        jobs = [(r, scratch, args) for r in results if args.force or not done(r)]
        print(f"{len(jobs)} of {len(results)} results to simulate", flush=True)
        with multiprocessing.Pool(args.jobs) as pool:
            for run, held, error in pool.imap(simulate_one, jobs):
                if error:
                    print(f"{run}: {error}", file=sys.stderr)
                    failed += 1
                else:
                    print(f"{run}: held in {held} of 6", flush=True)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    summary = subprocess.run([args.binary, "summarize", str(folder), "--out", str(folder)],
                             capture_output=True, text=True, check=False)
    if summary.returncode != 0:
        print(f"grasp-viz summarize failed: {summary.stderr.strip()}", file=sys.stderr)
        return 1
    print(f"wrote {len(jobs) - failed} verdicts and {folder}/summary.csv, summary.md")
    return 1 if failed else 0


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        epilog="The protocol: " + __doc__.split("\n\n")[1].replace("\n", " "))
    parser.add_argument("inputs", nargs="*", metavar="RESULT.json",
                        help="result files (or scenes from `grasp-viz export mjcf`)")
    parser.add_argument("--friction", type=float, default=0.5,
                        help="sliding friction of every geom (default 0.5)")
    parser.add_argument("--density", type=float, default=None,
                        help="object density, kg/m^3 (default: the result file's, else 500)")
    parser.add_argument("--squeeze", type=float, default=0.1,
                        help="target offset past the plan towards closing, rad or m (default 0.1)")
    parser.add_argument("--settle", type=float, default=1.0,
                        help="settling time after the squeeze, without gravity, s (default 1)")
    parser.add_argument("--duration", type=float, default=2.0,
                        help="time under gravity per direction, s (default 2)")
    parser.add_argument("--threshold", type=float, default=0.01,
                        help="largest displacement that still counts as held, m (default 0.01)")
    parser.add_argument("--gravity", type=float, default=9.81, help="m/s^2 (default 9.81)")
    parser.add_argument("--binary", default=default_binary(),
                        help="the grasp-viz binary (default: $GRASP_VIZ, else "
                             "target/release/grasp-viz of this checkout, else on PATH)")
    parser.add_argument("--keep", metavar="DIR",
                        help="write the exported scenes into DIR (default: a temporary folder)")
    parser.add_argument("--json", metavar="FILE", help="also write the report as JSON")
    parser.add_argument("--batch", metavar="DIR",
                        help="simulate every result in a batch folder and add the verdicts to "
                             "its summary")
    parser.add_argument("--force", action="store_true",
                        help="with --batch, simulate results that already have a verdict")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="simulations at once with --batch (default: the number of cores)")
    args = parser.parse_args()
    if args.batch:
        return run_batch(args)
    if not args.inputs:
        parser.error("give result files, or --batch DIR")

    folder = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="hold_in_mujoco_"))
    folder.mkdir(parents=True, exist_ok=True)
    results, failed = [], 0
    try:
        for i, item in enumerate(args.inputs):
            path = Path(item)
            scene = path
            if path.suffix != ".xml":
                scene = folder / f"{i:02d}_{path.name.split('.')[0]}.xml"
                error = export(args.binary, path, scene, args)
                if error:
                    print(f"{item}: {error}", file=sys.stderr)
                    failed += 1
                    continue
            try:
                r = simulate(scene, args)
            except ValueError as e:
                print(f"{item}: MuJoCo cannot use {scene}: {e}", file=sys.stderr)
                failed += 1
                continue
            r["input"] = item
            results.append(r)
            print_result(item, r)
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)

    print(f"\nfriction {args.friction}, squeeze {args.squeeze}, settle {args.settle} s, "
          f"{args.duration} s per direction, threshold {args.threshold * 1e3:g} mm")
    for r in results:
        verdicts = " ".join(f"{d['gravity']}:{'held' if d['held'] else 'dropped'}"
                            for d in r["directions"])
        print(f"  {r['input']}: held in {r['held']} of 6 ({verdicts}); "
              f"overlap at the plan {r['overlap_at_plan_m'] * 1e3:.3f} mm")
    if args.json:
        report = {"protocol": protocol(args), "results": results}
        write_whole(Path(args.json), json.dumps(report, indent=2) + "\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
