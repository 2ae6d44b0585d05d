"""The plotting scripts' reader: the moorfarm Python package's result reader (src/python/moorfarm/
results.py, h5py and numpy only), read from the source tree when the package is not installed,
with a script's error handling: a bad file or case is one line on stderr and exit 2.

    import moorfarm_h5
    with moorfarm_h5.open_file("out.h5") as r:      # a run, or a batch (then give case=)
        t, tension, names = r.line_tension(case=3)  # [T], [T, L, 2] (end A, end B), [L]
"""
import importlib.util
import os
import sys

_spec = importlib.util.spec_from_file_location(
    "moorfarm_results", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src", "python", "moorfarm", "results.py"))
_results = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_results)


def _exit(message):
    print(f"{sys.argv[0].split('/')[-1]}: {message}", file=sys.stderr)
    raise SystemExit(2)


class Results(_results.Results):
    def fail(self, message):
        _exit(f"{self.path}: {message}")


def open_file(path):
    try:
        return Results(path)
    except (OSError, KeyError) as e:
        _exit(f"{path}: not a moorfarm result or batch file ({e})")
