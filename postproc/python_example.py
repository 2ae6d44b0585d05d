#!/usr/bin/python3
"""moorfarm from Python, step by step (run it as a script, or paste the cells into a notebook).

    python3 postproc/python_example.py [-o python_example.png]

Needs the moorfarm package: installed by `bash .ci/setup`, or from a build tree with
PYTHONPATH=build/python.
"""
# %% The static equilibrium of the OC4 mooring, without a result file.
import argparse
import os
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import moorfarm  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("-o", "--output", default="python_example.png")
args = ap.parse_args()
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
farm = os.path.join(root, "farm", "oc4_semi.yaml")
print(moorfarm.build())
eq = moorfarm.statics(farm)
for name, (ta, tb) in zip(eq["lines"], eq["tension"]):
    print(f"{name}: anchor {ta / 1e3:.1f} kN, fairlead {tb / 1e3:.1f} kN")

# %% A run in a sea state given as overrides (the command line's --set, as a dict).
out = os.path.join(tempfile.mkdtemp(), "oc4_jonswap.h5")
r = moorfarm.run(farm, out, overrides={"solver.duration": 120, "output.interval": 0.2,
                                       "environment.waves": {"type": "jonswap", "hs": 6.0, "tp": 10.0, "seed": 3}})
print(r.summary["log"].strip().split("\n")[-1])
t, tension, names = r.line_tension()              # [T] s, [T, L, 2] N, line names
_, units, what = r.dataset("/lines/tension_b")
print(f"/lines/tension_b [{units}]: {what}")

# %% The same platform driven by a coupled code: here a surge of 4 m over 60 s.
c = moorfarm.Coupling(farm)
pose = np.zeros((len(c.platforms), 6))
c.init(pose)
coupled_t, coupled_fx = [], []
for i in range(1, 601):
    pose[:, 0] = 4.0 * np.sin(2 * np.pi * i * 0.2 / 60.0)
    c.step(pose, 0.2)
    coupled_t.append(c.time)
    coupled_fx.append(c.loads()[0, 0])

# %% Plot both.
fig, (a, b) = plt.subplots(2, 1, figsize=(8, 6), constrained_layout=True)
for k, name in enumerate(names):
    a.plot(t, tension[:, k, 1] / 1e3, label=name)
a.set(xlabel="t [s]", ylabel="fairlead tension [kN]", title="OC4 in JONSWAP Hs 6 m, Tp 10 s")
a.legend()
b.plot(coupled_t, np.array(coupled_fx) / 1e3)
b.set(xlabel="t [s]", ylabel="mooring surge force [kN]", title="coupled: 4 m surge over 60 s")
fig.savefig(args.output, dpi=90)
print("wrote", args.output)
r.f.close()
