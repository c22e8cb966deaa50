#!/usr/bin/python3
"""field's memory follows the snapshots, not the grid the dataset declares.

The bundled 3 x 3 sample and a copy that declares 2048 x 2048 cells (the limit) hold the same
eleven snapshots; `field --plot` on both must peak within a few MB of each other. Per-cell
arrays (two 4-million-cell fields, a plot of the declared grid: 16 GB) would not.

usage: check_memory_scaling.py HOMINGLAB_CLI SOURCE_ROOT
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

MARGIN_KB = 24 * 1024  # measured: 1.5 MB apart (RelWithDebInfo); one dense field is 64 MB


def peak_kb(cmd):
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = p.stdout.read().decode(errors="replace")
    _, status, usage = os.wait4(p.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {os.waitstatus_to_exitcode(status)}:\n{out}")
    return usage.ru_maxrss  # KB on Linux


def main():
    cli, root = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        small = os.path.join(tmp, "small")
        big = os.path.join(tmp, "big")
        shutil.copytree(os.path.join(root, "datasets", "lab-stereo"), small)
        shutil.copytree(small, big)
        yaml = os.path.join(big, "dataset.yaml")
        text = open(yaml).read()
        declared, n = re.subn(r"size: \[3, 3\]", "size: [2048, 2048]", text)
        if n != 1:
            sys.exit("FAIL: the sample's dataset.yaml no longer declares size: [3, 3]")
        open(yaml, "w").write(declared)
        peaks = {}
        for name, ds in (("3 x 3", small), ("2048 x 2048", big)):
            out = os.path.join(tmp, name.replace(" ", ""))
            peaks[name] = peak_kb([cli, "field", ds, "--home", "home", "--method", "alv,rigid", "--no-cache",
                                   "--out", out + ".csv", "--plot", out + ".svg"])
        print(f"[ measured ] field --plot peak: {peaks['3 x 3'] / 1024:.1f} MB on 3 x 3 cells, "
              f"{peaks['2048 x 2048'] / 1024:.1f} MB on 2048 x 2048 declared cells")
        if peaks["2048 x 2048"] > peaks["3 x 3"] + MARGIN_KB:
            sys.exit(f"FAIL: the declared grid costs {(peaks['2048 x 2048'] - peaks['3 x 3']) / 1024:.1f} MB "
                     f"more (allowed {MARGIN_KB / 1024:.0f})")
        with open(os.path.join(tmp, "3x3-home-alv.svg")) as a, open(os.path.join(tmp, "2048x2048-home-alv.svg")) as b:
            if a.read() != b.read():
                sys.exit("FAIL: the plot of the same snapshots differs with the declared grid's size")
    print("ok")


main()
