"""Two batch files compared dataset by dataset, to the bit (float64 by their bits, NaN
included), but for what depends on the run and not on the cases: each case's wall time, its
group's size, and which case's statics it reused. Used by killed_batch.sh and kill_anytime.sh.
"""
import h5py
import numpy as np

RUN_DEPENDENT = ("cases/wall_time", "cases/ranks", "cases/statics_from")


def compared(ref, cut):
    """(datasets compared, the first that differs or None) of two open batch files."""
    names = []
    ref.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
    names = [n for n in names if n not in RUN_DEPENDENT]
    for n in names:
        a, b = ref[n][()], cut[n][()]
        same = np.array_equal(a.view(np.uint64), b.view(np.uint64)) if a.dtype == np.float64 else np.array_equal(a, b)
        if not same:
            return len(names), n
    return len(names), None
