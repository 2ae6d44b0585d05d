#!/usr/bin/python3
"""Plot line tensions and platform motion over time, from a run or from one case of a batch.

    postproc/plot_series.py OUT.h5 [-o series.png] [--lines T1.LE T2.LS] [--end a|b|both]
    postproc/plot_series.py BATCH.h5 --case 3 [-o series.png] ...

Top: the chosen lines' end tensions [kN]. Below (when the file has bodies): every body's
surge, heave and pitch relative to where it started. A batch keeps series only for the
channels its job lists under `series`.
"""
import argparse

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import moorfarm_h5  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result", help="moorfarm result file or batch file (HDF5)")
    ap.add_argument("-o", "--output", default="series.png", help="PNG to write")
    ap.add_argument("--case", type=int, help="the case of a batch file")
    ap.add_argument("--lines", nargs="*", help="line names to plot (default: all)")
    ap.add_argument("--end", choices=["a", "b", "both"], default="b", help="which end's tension (default b)")
    args = ap.parse_args()

    with moorfarm_h5.open_file(args.result) as r:
        t, tension, names = r.line_tension(args.case)
        pose = r.body_pose(args.case)
        title = f"{args.result}" + (f", case {args.case}: {r.case_label(args.case)}" if r.batch else f" ({r.status})")
        events = r.events(args.case)
        wanted = args.lines or names
        missing = [n for n in wanted if n not in names]
        if missing:
            r.fail(f"no line named {', '.join(missing)}; lines: {', '.join(names)}")
    ends = {"a": [0], "b": [1], "both": [0, 1]}[args.end]
    rows = 2 if pose is not None else 1
    fig, axes = plt.subplots(rows, 1, figsize=(9, 3.6 * rows), sharex=True, squeeze=False)
    ax = axes[0, 0]
    for name in wanted:
        k = names.index(name)
        for e in ends:
            ax.plot(t, tension[:, k, e] / 1e3, lw=1, label=f"{name} end {'AB'[e]}")
    for time, line, cause in events:
        ax.axvline(time, color="k", lw=0.6, ls=":")
        ax.annotate(f"{names[line]} ({cause})", (time, 1), xycoords=("data", "axes fraction"), rotation=90,
                    va="top", ha="right", fontsize=7)
    ax.set_ylabel("tension [kN]")
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="x-small", ncol=4)
    if pose is not None:
        tp, p, bodies = pose
        ax = axes[1, 0]
        for b, name in enumerate(bodies):
            rel = p[:, b, :] - p[0, b, :]
            ax.plot(tp, rel[:, 0], lw=1, label=f"{name} surge [m]")
            ax.plot(tp, rel[:, 2], lw=1, ls="--", label=f"{name} heave [m]")
            ax.plot(tp, np.degrees(rel[:, 4]), lw=1, ls=":", label=f"{name} pitch [deg]")
        ax.set_ylabel("motion from the start")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="x-small", ncol=3)
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"plot_series: wrote {args.output}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
