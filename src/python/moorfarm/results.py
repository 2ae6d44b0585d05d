"""Read moorfarm result files and batch files (postproc/README.md) into plain numpy arrays,
with the names and units the files carry; the plotting
scripts of postproc/ read through it too (postproc/moorfarm_h5.py).

    import moorfarm
    with moorfarm.open_results("out.h5") as r:      # a run, or a batch (then give case=)
        t, tension, names = r.line_tension(case=3)  # [T], [T, L, 2] (end A, end B), [L]
        pose, units, what = r.dataset("/bodies/pose")

Needs h5py and numpy only (no compiled part), so it also serves files on a machine without
moorfarm's library.
"""
import h5py
import numpy as np


class ResultError(ValueError):
    """A file that is not what a call needs: a case that did not finish, a series not kept."""


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


class Results:
    """A run file or a batch file, opened read-only."""

    def __init__(self, path):
        self.path = path
        self.f = h5py.File(path, "r")
        self.batch = _text(self.f.attrs.get("format", b"")).startswith("moorfarm batch")
        self.status = _text(self.f.attrs.get("status", b""))
        self.line_names = [_text(n) for n in self.f["/lines/names"][()]]
        self.body_names = [_text(n) for n in self.f["/bodies/names"][()]] if "/bodies/names" in self.f else []

    def _read(self, name):
        """A run file's dataset: along its time axis (or the events' rows) only the records the
        file says it holds (attribute `records`, `event_rows`): a killed run's rows past them may
        be half written."""
        d = self.f[name]
        if self.batch or not d.maxshape or d.maxshape[0] is not None:
            return d[()]
        count = "event_rows" if name.strip("/") == "events" else "records"
        n = int(self.f.attrs.get(count, d.shape[0]))
        return d[:min(n, d.shape[0])]

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.f.close()

    def fail(self, message):
        raise ResultError(f"{self.path}: {message}")

    def dataset(self, name):
        """A dataset's values, its units and its description: (array, units, description)."""
        if name not in self.f:
            names = []
            self.f.visititems(lambda n, o: names.append("/" + n) if isinstance(o, h5py.Dataset) else None)
            self.fail(f"no dataset {name}; the file has: {', '.join(sorted(names))}")
        d = self.f[name]
        return self._read(name), _text(d.attrs.get("units", b"")), _text(d.attrs.get("description", b""))

    @property
    def attributes(self):
        """The file's attributes (farm, status, scheme, dt, wave_ramp, wind_* ...) as a dict."""
        return {k: (_text(v) if isinstance(v, (bytes, str)) else v) for k, v in self.f.attrs.items()}

    # --- batches -------------------------------------------------------------------------
    @property
    def cases(self):
        return len(self.f["/cases/status"]) if self.batch else 1

    def case_label(self, case):
        return _text(self.f["/cases/label"][case]) if self.batch else self.path

    def check_case(self, case):
        """A batch needs a finished case; a run takes no case."""
        if not self.batch:
            if case is not None:
                self.fail("a run file has no cases; drop --case")
            return
        if case is None:
            self.fail(f"a batch file: choose a case with --case (0 to {self.cases - 1})")
        if not 0 <= case < self.cases:
            self.fail(f"no case {case}; the batch has cases 0 to {self.cases - 1}")
        status = int(self.f["/cases/status"][case])
        if status != 1:
            why = _text(self.f["/cases/error"][case]) if status == 2 else "it has not run yet"
            self.fail(f"case {case} did not finish: {why}")

    def finished(self):
        """Indices of the finished cases of a batch."""
        return np.flatnonzero(self.f["/cases/status"][()] == 1)

    def parameter(self, key):
        """Every case's value of a varied key (NaN where it is not a number)."""
        names = [_text(n) for n in self.f["/cases/parameter_names"][()]]
        if key not in names:
            self.fail(f"the job does not vary '{key}'; it varies: {', '.join(names) or 'nothing'}")
        return self.f["/cases/parameters"][:, names.index(key)]

    # --- time series -----------------------------------------------------------------------
    def line_tension(self, case=None):
        """Times [T], end tensions [T, L, 2] (end A, end B) [N], line names."""
        self.check_case(case)
        if self.batch:
            if "/series/line_tension" not in self.f:
                self.fail("the batch kept no line tension series (job key series: [line_tension])")
            return self.f["/series/time"][()], self.f["/series/line_tension"][case], self.line_names
        a, b = self._read("/lines/tension_a"), self._read("/lines/tension_b")
        return self._read("/time"), np.stack([a, b], axis=-1), self.line_names

    def body_pose(self, case=None):
        """Times [T], poses [T, B, 6] (x, y, z [m], roll, pitch, yaw [rad]), body names; None without bodies."""
        self.check_case(case)
        if self.batch:
            if "/series/body_pose" not in self.f:
                return None
            return self.f["/series/time"][()], self.f["/series/body_pose"][case], self.body_names
        if "/bodies/pose" not in self.f:
            return None
        return self._read("/time"), self._read("/bodies/pose"), self.body_names

    # --- failures --------------------------------------------------------------------------
    def events(self, case=None):
        """Failures in order: a list of (time [s], line index, cause)."""
        self.check_case(case)
        if self.batch:
            n = min(int(self.f["/events/count"][case]), self.f["/events/time"].shape[1])
            causes = ["time", "tension", "breaking"]
            return [(float(self.f["/events/time"][case, i]), int(self.f["/events/line"][case, i]),
                     causes[int(self.f["/events/cause"][case, i])]) for i in range(n)]
        rows = self._read("/events")
        return [(float(r["time"]), self.line_names.index(_text(r["line"])), _text(r["cause"])) for r in rows]

    def line_ends(self):
        """Each line's end A and end B position at the start [L, 2, 3] [m]."""
        if self.batch:
            return self.f["/lines/end_position"][()]
        if "/points/position" not in self.f:
            self.fail("the run kept no point positions (output.points: false): no map can be drawn")
        p = self.f["/points/position"][0]
        a, b = self.f["/lines/end_a_point"][()], self.f["/lines/end_b_point"][()]
        return np.stack([p[a], p[b]], axis=1)


def open_results(path):
    """A result or batch file, opened read-only (ResultError if it is not one)."""
    try:
        return Results(path)
    except (OSError, KeyError) as e:
        raise ResultError(f"{path}: not a moorfarm result or batch file ({e})") from None
