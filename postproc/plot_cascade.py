#!/usr/bin/python3
"""Plot a failure cascade: a map of the farm with the failed lines coloured by the order they
failed in, and a timeline of the failures. From a run, or one case of a batch; for a whole
batch (no --case), the map shows how often each line failed and the chart the probability of
k failed lines.

    postproc/plot_cascade.py OUT.h5 [-o cascade.png]
    postproc/plot_cascade.py BATCH.h5 --case 3 [-o cascade.png]
    postproc/plot_cascade.py BATCH.h5 [-o cascade.png]

Lines are drawn straight between their ends as placed at the start (plan view, x east, y north).
"""
import argparse

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import cm, colors  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

import moorfarm_h5  # noqa: E402

MARKERS = {"time": "s", "tension": "o", "breaking": "^"}


def draw_lines(ax, ends, colour_of, width_of):
    for k, (a, b) in enumerate(ends):
        ax.plot([a[0], b[0]], [a[1], b[1]], color=colour_of(k), lw=width_of(k), solid_capstyle="round")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, alpha=0.2)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result", help="moorfarm result file or batch file (HDF5)")
    ap.add_argument("-o", "--output", default="cascade.png", help="PNG to write")
    ap.add_argument("--case", type=int, help="one case of a batch file")
    args = ap.parse_args()

    with moorfarm_h5.open_file(args.result) as r:
        ends = r.line_ends()
        names = r.line_names
        whole_batch = r.batch and args.case is None
        if whole_batch:
            done = r.finished()
            if len(done) == 0:
                r.fail("no finished case yet")
            failed = r.f["/summary/line_failed"][()][done]
            p_line = failed.mean(axis=0)
            counts = np.bincount(failed.sum(axis=1), minlength=len(names) + 1) / len(done)
            title = f"{args.result}: {len(done)} finished cases"
        else:
            events = r.events(args.case)
            title = f"{args.result}" + (f", case {args.case}: {r.case_label(args.case)}" if r.batch else "")
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 5.2), gridspec_kw={"width_ratios": [1.1, 1]})
    if whole_batch:
        cmap = matplotlib.colormaps["Reds"]
        draw_lines(ax, ends, lambda k: cmap(0.15 + 0.85 * p_line[k]) if p_line[k] > 0 else "0.7",
                   lambda k: 1.0 + 3.0 * p_line[k])
        fig.colorbar(cm.ScalarMappable(norm=colors.Normalize(0, 1), cmap=cmap), ax=ax, label="probability the line fails")
        ax.set_title("how often each line failed", fontsize=9)
        ks = np.arange(len(counts))
        keep = ks <= max(1, int(np.max(np.nonzero(counts)[0])) + 1)
        ax2.bar(ks[keep], counts[keep], color="tab:red")
        ax2.set_xlabel("lines failed in a case")
        ax2.set_ylabel("probability")
        ax2.set_title("probability of k failed lines", fontsize=9)
        ax2.grid(True, axis="y", alpha=0.3)
    else:
        order = {}
        for i, (t, line, cause) in enumerate(events):
            order.setdefault(line, i)
        cmap = matplotlib.colormaps["viridis"]
        n = max(len(events), 1)
        draw_lines(ax, ends, lambda k: cmap(order[k] / max(n - 1, 1)) if k in order else "0.75",
                   lambda k: 3.0 if k in order else 1.0)
        for line, i in order.items():
            mid = ends[line].mean(axis=0)
            ax.annotate(str(i + 1), mid[:2], fontsize=8, ha="center", va="center",
                        bbox=dict(boxstyle="circle,pad=0.2", fc="white", ec=cmap(i / max(n - 1, 1))))
        ax.set_title("failed lines, numbered and coloured in the order they failed (grey: intact)", fontsize=9)
        if events:
            for i, (t, line, cause) in enumerate(events):
                ax2.scatter(t, i + 1, color=cmap(i / max(n - 1, 1)), marker=MARKERS.get(cause, "o"), s=50, zorder=3)
                ax2.annotate(f"  {names[line]} ({cause})", (t, i + 1), fontsize=8, va="center")
            ax2.set_ylim(0.3, len(events) + 0.7)
            ax2.invert_yaxis()
            ax2.yaxis.set_major_locator(MaxNLocator(integer=True))
            t_all = [e[0] for e in events]
            ax2.set_xlim(min(0.0, min(t_all)), max(t_all) * 1.35 + 1.0)
        else:
            ax2.text(0.5, 0.5, "no line failed", ha="center", va="center", transform=ax2.transAxes)
        ax2.set_xlabel("time [s]")
        ax2.set_ylabel("failure")
        ax2.set_title("timeline (square: timed, circle: tension threshold, triangle: breaking strength)", fontsize=9)
        ax2.grid(True, alpha=0.3)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"plot_cascade: wrote {args.output}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
