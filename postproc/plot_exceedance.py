#!/usr/bin/python3
"""Plot exceedance curves of the largest line tension across the finished cases of a batch.

    postproc/plot_exceedance.py BATCH.h5 [-o exceedance.png] [--lines T2.LS T4.LE]
    postproc/plot_exceedance.py BATCH.h5 --by environment.waves.hs [-o exceedance.png]

Each case contributes its largest tension (over time and both ends) per line; a curve shows,
for a tension T, the fraction of cases whose maximum exceeded T (Weibull plotting positions
1 - i / (n + 1), the convention of the batch file's /statistics). Without --by: one curve per
line and, bold, the farm (the largest line in each case). With --by KEY: the farm curve for
every value of a key the job varies.
"""
import argparse

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import moorfarm_h5  # noqa: E402


def curve(ax, values, **kw):
    x = np.sort(values)
    p = 1.0 - np.arange(1, len(x) + 1) / (len(x) + 1.0)
    ax.step(x / 1e3, p, where="post", **kw)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("batch", help="moorfarm batch file (HDF5)")
    ap.add_argument("-o", "--output", default="exceedance.png", help="PNG to write")
    ap.add_argument("--lines", nargs="*", help="lines to draw (default: all)")
    ap.add_argument("--by", help="one farm curve per value of this varied key")
    args = ap.parse_args()

    with moorfarm_h5.open_file(args.batch) as r:
        if not r.batch:
            r.fail("not a batch file (exceedance needs the cases of a batch)")
        done = r.finished()
        if len(done) < 2:
            r.fail(f"{len(done)} finished cases: an exceedance curve needs at least two")
        tmax = r.f["/summary/tension_max"][()][done].max(axis=2)  # [case, line]
        names = r.line_names
        wanted = args.lines or names
        missing = [n for n in wanted if n not in names]
        if missing:
            r.fail(f"no line named {', '.join(missing)}; lines: {', '.join(names)}")
        groups = None
        if args.by:
            values = r.parameter(args.by)[done]
            groups = sorted(set(values.tolist()))
        status = r.status
    fig, ax = plt.subplots(figsize=(8, 5))
    if groups is None:
        for name in wanted:
            curve(ax, tmax[:, names.index(name)], lw=1, alpha=0.8, label=name)
        curve(ax, tmax.max(axis=1), lw=2.5, color="k", label="farm (largest line)")
    else:
        for v in groups:
            sel = values == v
            curve(ax, tmax[sel].max(axis=1), lw=2, label=f"{args.by} = {v:g} ({sel.sum()} cases)")
    ax.set_yscale("log")
    ax.set_xlabel("largest tension in the case [kN]")
    ax.set_ylabel("probability of exceedance")
    ax.set_title(f"{args.batch}: {len(done)} finished cases ({status})", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="x-small", ncol=2)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"plot_exceedance: wrote {args.output}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
