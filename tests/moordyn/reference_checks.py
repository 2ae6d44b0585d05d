"""What the scripts that run MoorDyn's reference-data checks share (quasi_static_check.py,
lowe_langley_check.py): their command line and their markdown table."""
import os
import sys
import tempfile


def run(doc, columns, cases, check):
    """`SCRIPT MOORDYN_SOURCE/tests/Mooring [moorfarm]`: print the table's head (`columns`), then
    check(exe, mooring_folder, case, work_folder) -> bool for every case, which prints its row.
    Returns the exit status: 0 if every case passed, 1 if one failed, 2 without arguments."""
    if len(sys.argv) < 2:
        print(doc)
        return 2
    mooring = os.path.abspath(sys.argv[1])
    exe = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "src", "moorfarm")
    print("| " + " | ".join(columns) + " |")
    print("|" + " --- |" * len(columns), flush=True)
    ok = True
    with tempfile.TemporaryDirectory() as work:
        for case in cases:
            ok = check(exe, mooring, case, work) and ok
    return 0 if ok else 1
