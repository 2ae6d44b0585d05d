# gdb script (gdb -x): SIGKILL the batch inside its final statistics write, at the point
# KILL_AT names: "write:K" (the K-th H5Dwrite into the statistics copy), "close" (closing the
# copy) or "rename" (just before the copy replaces the batch file). Armed when the copy
# OUT.h5.statistics.partial is opened, so every earlier write (the cases' rows) runs freely.
import os

import gdb

point = os.environ["KILL_AT"]
armed = [False]
reached = []
writes = [0]


def kill_here(why):
    reached.append(why)
    return True  # stops the inferior; the kill follows "run" below


class Open(gdb.Breakpoint):
    def stop(self):
        name = gdb.parse_and_eval("(const char*)$rdi").string()
        if name.endswith(".statistics.partial"):
            armed[0] = True
        return False


class Write(gdb.Breakpoint):
    def stop(self):
        if not armed[0] or not point.startswith("write:"):
            return False
        writes[0] += 1
        return writes[0] == int(point.split(":")[1]) and kill_here(f"statistics write {writes[0]}")


class Close(gdb.Breakpoint):
    def stop(self):
        return armed[0] and point == "close" and kill_here("closing the statistics copy")


class Rename(gdb.Breakpoint):
    def stop(self):
        return armed[0] and point == "rename" and kill_here("the rename of the statistics copy")


gdb.execute("set breakpoint pending on")
gdb.execute("set pagination off")
Open("H5Fopen", internal=True)
Write("H5Dwrite", internal=True)
Close("H5Fclose", internal=True)
Rename("rename", internal=True)
gdb.execute("run")
if reached:
    print(f"kill_in_statistics: SIGKILL at {reached[0]}")
    gdb.execute("kill")
