#!/usr/bin/python3
"""Plot line end tensions over time from a moorfarm result file.

    postproc/plot_tensions.py OUT.h5 [-o tensions.png] [--lines T1.L1 T1.L2] [--end a|b|both]

Reads /time, /lines/names and /lines/tension_a|b (see README "Result file reference").
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result", help="moorfarm result file (HDF5)")
    ap.add_argument("-o", "--output", default="tensions.png", help="PNG to write")
    ap.add_argument("--lines", nargs="*", help="line names to plot (default: all)")
    ap.add_argument("--end", choices=["a", "b", "both"], default="b", help="which end's tension")
    args = ap.parse_args()

    with h5py.File(args.result, "r") as f:
        status = f.attrs.get("status", b"")
        status = status.decode() if isinstance(status, bytes) else str(status)
        t = f["/time"][:]
        names = [n.decode() if isinstance(n, bytes) else str(n) for n in f["/lines/names"][:]]
        ends = ["a", "b"] if args.end == "both" else [args.end]
        data = {e: f[f"/lines/tension_{e}"][:] for e in ends}
    wanted = args.lines or names
    missing = [n for n in wanted if n not in names]
    if missing:
        print(f"plot_tensions: no line named {', '.join(missing)} in {args.result}; "
              f"lines: {', '.join(names)}", file=sys.stderr)
        return 2
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for name in wanted:
        k = names.index(name)
        for e in ends:
            ax.plot(t, data[e][:, k] / 1e3, label=f"{name} end {e.upper()}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tension [kN]")
    ax.set_title(f"{args.result} ({status})")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", ncol=2)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"plot_tensions: wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
