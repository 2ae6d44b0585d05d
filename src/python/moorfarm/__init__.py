"""moorfarm from Python: run or solve the statics of a farm (a YAML farm file or a MoorDyn
deck), couple it step by step to a code that moves its platforms, and read the results as
numpy arrays with their names and units.

    import moorfarm
    eq = moorfarm.statics("farm/oc4_semi.yaml")
    print(eq["lines"][0], eq["tension"][0, 1])           # a line's fairlead (end B) tension [N]

    r = moorfarm.run("farm/oc4_semi.yaml", "out.h5", overrides={"solver.duration": 60})
    t, tension, names = r.line_tension()                  # [T], [T, L, 2] [N], [L]

    c = moorfarm.Coupling("farm/oc4_semi.yaml")
    pose = numpy.zeros((len(c.platforms), 6))            # surge, sway, heave [m], roll, pitch, yaw [rad]
    c.init(pose)                                          # the static equilibrium there
    c.step(pose, 0.1)                                     # lines stepped 0.1 s, poses linear over it
    loads = c.loads()                                     # (platforms, 6): force [N], moment [N m]

`overrides` are the command line's --set: a dict of dotted keys to values (numbers, strings,
lists and dicts, written as YAML flow), e.g. {"environment.waves": {"type": "jonswap", "hs": 6,
"tp": 10}, "templates.oc4.lines.L1.segments": 40}. Bad input raises InputError (a ValueError)
naming the file, line and key; a solve that fails raises NumericalError (a RuntimeError).
MPI is started on import unless the host started it (mpi4py), and finished at exit if it was
moorfarm's; every call here runs on one rank.
"""
import atexit
import json

from . import _core
from .results import ResultError, Results, open_results

InputError = _core.InputError
NumericalError = _core.NumericalError
__version__ = _core.version()
atexit.register(_core.finalize)

__all__ = ["run", "statics", "Coupling", "Results", "open_results", "ResultError", "InputError",
           "NumericalError", "build"]


def build():
    """What this library is: version, commit, compiler, flags and SIMD path (as --version)."""
    return _core.build()


def _sets(overrides):
    """A dict of dotted keys to values as --set texts: strings as given (YAML), the rest as JSON,
    which YAML reads as its flow style."""
    out = []
    for key, value in (overrides or {}).items():
        out.append(f"{key}={value if isinstance(value, str) else json.dumps(value)}")
    return out


def run(farm, output, overrides=None, force=False, statics_only=False):
    """`moorfarm run FARM -o OUTPUT`: statics, then the dynamics; returns the result file opened
    (Results). The summary the command line prints is in .summary. A failed run raises; its file
    then says status "failed: ..."."""
    summary = _core.run(str(farm), str(output), _sets(overrides), statics_only, force)
    r = open_results(str(output))
    r.summary = summary
    return r


def statics(farm, overrides=None, force=False):
    """The static equilibrium, without a result file: a dict with "lines" (names), "tension"
    ((L, 2): end A, end B [N]), "bodies" (names), "body_pose" ((B, 6): x, y, z [m], roll, pitch,
    yaw [rad]), "iterations", "residual" [m/s^2] and "converged"."""
    return _core.statics(str(farm), _sets(overrides), force)


class Coupling(_core.Coupling):
    """The C coupling interface for Python (src/api/README.md): `platforms`
    (names, the order of poses and loads), init(poses), step(poses, dt), loads(), time,
    line_tensions() ({"lines", "tension" (L, 2) [N]} at the last step), save() and restore()
    (one saved state to return to, for predictor-corrector hosts)."""

    def __init__(self, farm, overrides=None, comm=None):
        """`comm`: an mpi4py communicator (or its Fortran handle) to split the farm over its
        ranks, every rank then making the same calls; None: this process alone."""
        super().__init__(str(farm), _sets(overrides), comm)
