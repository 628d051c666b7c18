#!/usr/bin/env python3
"""Table III raw against the full pipeline: the three planners alone and with everything after.

Reads two batch folders of `grasp-viz batch scenes/*.toml --methods ipcc,closeness,anneal`,
one run with `--raw` (the planner alone: the scene's pose only, no closing stage, no stage-end
selection, no refinement) and one without (the full pipeline), each checked in MuJoCo
(`tools/hold_in_mujoco.py --batch DIR`, which writes `<run>.physics.json` beside each result).
Prints, per object, each planner's Q-inf (the paper's criterion, at the scene's alpha), Q1 and
the directions held in MuJoCo, raw and full; then per planner and mode the totals: grasps held
in all six directions in MuJoCo and by the project's own verdict, how often the two agree,
form closure, mean Q1, the
objects where IPCC's Q-inf (and Q1) is at least the best baseline's, and the planning time.

    python3 tools/table3_report.py RAW_DIR FULL_DIR [--markdown OUT.md]
"""

import argparse
import json
import statistics
import sys
from pathlib import Path

METHODS = ["ipcc", "closeness", "anneal"]
MODES = ["raw", "full"]


def read(folder):
    """{(scene, method): figures} of the folder's results and their MuJoCo checks."""
    runs = {}
    for path in sorted(Path(folder).glob("*.result.json")):
        name = path.name[: -len(".result.json")]
        scene, _, method = name.rpartition(".")
        if method not in METHODS:
            continue
        result = json.loads(path.read_text())
        physics_path = path.with_name(name + ".physics.json")
        physics = json.loads(physics_path.read_text()) if physics_path.exists() else None
        evaluation = result.get("evaluation") or {}
        loads = (evaluation.get("simulated") or {}).get("loads") or []
        runs[(scene, method)] = {
            "q_inf": result["q_inf"]["final"],
            "q1": evaluation.get("q1", 0.0),
            "form_closure": bool(evaluation.get("form_closure")),
            "verdict": sum(1 for load in loads if load.get("holds")),
            "mujoco": None if physics is None else physics["held"],
            "seconds": result["timing"]["total_s"],
        }
    return runs


def at_least_best_baseline(runs, scenes, key):
    """Objects where IPCC's figure `key` is at least the best baseline's."""
    count = 0
    for scene in scenes:
        ipcc = runs.get((scene, "ipcc"))
        others = [runs.get((scene, m)) for m in METHODS[1:]]
        if ipcc and all(others) and ipcc[key] >= max(o[key] for o in others):
            count += 1
    return count


def table(raw, full):
    scenes = sorted({s for s, _ in raw} | {s for s, _ in full})
    out = []
    head = ["object"] + [f"{m} {mode}" for m in METHODS for mode in MODES]
    out.append("| " + " | ".join(head) + " |")
    out.append("|" + "---|" * len(head))
    for scene in scenes:
        cells = [scene]
        for method in METHODS:
            for runs in (raw, full):
                r = runs.get((scene, method))
                if r is None:
                    cells.append("–")
                    continue
                mujoco = "?" if r["mujoco"] is None else r["mujoco"]
                cells.append(f"{r['q_inf']:.2e} / {r['q1']:.3f} / {mujoco}")
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append("Each cell: Q-inf (m^2, the scene's alpha) / Q1 / directions held in MuJoCo (of 6).")
    out.append("")
    out.append(
        "| planner | mode | MuJoCo 6/6 | verdict 6/6 | verdict agrees | form closure | mean Q1 "
        "| planning (s) |"
    )
    out.append("|---|---|---|---|---|---|---|---|")
    for method in METHODS:
        for mode, runs in zip(MODES, (raw, full)):
            rows = [runs[(s, method)] for s in scenes if (s, method) in runs]
            if not rows:
                continue
            held = sum(1 for r in rows if r["mujoco"] == 6)
            verdict = sum(1 for r in rows if r["verdict"] == 6)
            agrees = sum(1 for r in rows if (r["verdict"] == 6) == (r["mujoco"] == 6))
            closure = sum(1 for r in rows if r["form_closure"])
            q1 = statistics.mean(r["q1"] for r in rows)
            seconds = sum(r["seconds"] for r in rows)
            out.append(
                f"| {method} | {mode} | {held}/{len(rows)} | {verdict}/{len(rows)} | "
                f"{agrees}/{len(rows)} | {closure}/{len(rows)} | {q1:.3f} | {seconds:.0f} |"
            )
    out.append("")
    for mode, runs in zip(MODES, (raw, full)):
        q_inf = at_least_best_baseline(runs, scenes, "q_inf")
        q1 = at_least_best_baseline(runs, scenes, "q1")
        out.append(
            f"{mode}: IPCC's Q-inf at least the best baseline's on {q_inf} of {len(scenes)} "
            f"objects, its Q1 on {q1}."
        )
    return "\n".join(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("raw", help="batch folder of the --raw run")
    parser.add_argument("full", help="batch folder of the full pipeline's run")
    parser.add_argument("--markdown", help="also write the table to this file")
    args = parser.parse_args()
    text = table(read(args.raw), read(args.full))
    print(text)
    if args.markdown:
        Path(args.markdown).write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
