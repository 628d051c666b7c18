#!/usr/bin/env python3
"""The generated benchmark's table: per hand, family and split, how many grasps hold.

Reads `families.csv` (from `grasp-viz families`) and the `summary.csv` of one or more batch
folders whose results carry the physics columns (`tools/hold_in_mujoco.py --batch DIR`), and
prints, per hand and split, a row per family: objects planned, the share holding in all six
directions in MuJoCo, the share where the evaluation's verdict (the `holds` column; in a summary
older than it, all six directions or not) agrees with MuJoCo, and the median planning time;
then the split's totals. Scenes are matched by name (`<hand>_<object>`).

    python3 tools/family_report.py FAMILIES.csv BATCH_DIR... [--markdown OUT.md]
"""

import argparse
import csv
import statistics
import sys
from collections import defaultdict
from pathlib import Path


def read_rows(folders):
    rows = {}
    for folder in folders:
        with open(Path(folder) / "summary.csv", newline="") as f:
            for row in csv.DictReader(f):
                rows[row["scene"]] = row
    return rows


def verdict(row):
    """The evaluation's verdict of a summary row: `holds`, or six directions in older files."""
    if row.get("holds"):
        return row["holds"] == "true"
    return row["hold_directions"] == "6"


def share(k, n):
    return f"{k}/{n} ({100.0 * k / n:.0f}%)" if n else "–"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("families", help="families.csv of `grasp-viz families`")
    parser.add_argument("folders", nargs="+", help="batch folders with summary.csv")
    parser.add_argument("--markdown", help="also write the table to this file")
    args = parser.parse_args()
    rows = read_rows(args.folders)
    groups = defaultdict(list)
    missing = 0
    with open(args.families, newline="") as f:
        for obj in csv.DictReader(f):
            scene = Path(obj["scene"]).stem
            row = rows.get(scene)
            if row is None:
                missing += 1
                continue
            groups[(obj["hand"], obj["split"], obj["family"])].append(row)
    lines = []
    for hand in sorted({k[0] for k in groups}):
        for split in ("tuning", "validation"):
            keys = sorted(k for k in groups if k[0] == hand and k[1] == split)
            if not keys:
                continue
            lines += [f"\n### {hand}, {split} split\n",
                      "| family | planned | MuJoCo holds 6/6 | verdict agrees | median time (s) |",
                      "|---|---|---|---|---|"]
            total = []
            for key in keys + [None]:
                group = total if key is None else groups[key]
                if key is not None:
                    total += group
                sim = [r for r in group if r.get("mujoco_held")]
                held = sum(r["mujoco_held"] == "6" for r in sim)
                agree = sum((r["mujoco_held"] == "6") == verdict(r) for r in sim)
                times = [float(r["time_s"]) for r in group if r["time_s"]]
                median = f"{statistics.median(times):.1f}" if times else "–"
                name = "**all**" if key is None else key[2]
                lines.append(f"| {name} | {len(group)} | {share(held, len(sim))} | "
                             f"{share(agree, len(sim))} | {median} |")
    text = "\n".join(lines) + "\n"
    if missing:
        text += f"\n{missing} objects of {args.families} have no result in the folders.\n"
    print(text)
    if args.markdown:
        Path(args.markdown).write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
