#!/usr/bin/python3
"""The Debian packages (cmake/Packaging.cmake), built by CPack from this build tree.

Checks what `apt install ./hominglab_*.deb` on a clean Debian 12 relies on: both packages are
built; every dependency is a package this machine's apt sources (Debian 12) offer in a version
that satisfies it; the runtime package holds the programs, manual pages, completion, desktop
file and samples under /usr; its programs, unpacked into an empty root, run there on the
packaged sample.

usage: check_package.py BUILD_DIR
"""
import glob
import os
import re
import subprocess
import sys
import tempfile


def run(cmd, cwd=None, env=None):
    p = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}:\n{p.stdout}")
    return p.stdout


def expect(cond, what):
    if not cond:
        sys.exit(f"FAIL: {what}")


def candidates(packages):
    """Each package's candidate version in apt's sources (None: not offered), in one apt-cache call."""
    found = dict.fromkeys(packages)
    name = None
    for line in run(["apt-cache", "policy", *packages]).splitlines():
        if line and not line.startswith(" "):
            name = line.rstrip(":")
        elif line.startswith("  Candidate: ") and name in found:
            v = line.split(": ", 1)[1]
            found[name] = None if v == "(none)" else v
    return found


def check_depends(deb, siblings=()):
    depends = run(["dpkg-deb", "-f", deb, "Depends"]).strip()
    names = []
    clauses = depends.split(",")
    have_versions = candidates(sorted({re.match(r"\s*([a-z0-9.+-]+)", a).group(1)
                                       for c in clauses for a in c.split("|")} - set(siblings)))
    for clause in clauses:
        # "pkg (>= 1.2)" or alternatives "a | b": one alternative must be available.
        ok = False
        for alt in clause.split("|"):
            m = re.match(r"\s*([a-z0-9.+-]+)(?:\s*\(([<>=]+)\s*([^)]+)\))?\s*$", alt)
            expect(m is not None, f"unparsable dependency {alt!r} of {deb}")
            name, op, version = m.groups()
            have = siblings[name] if name in siblings else have_versions[name]
            if have is None:
                continue
            if op and subprocess.run(["dpkg", "--compare-versions", have,
                                      {">=": "ge", "<=": "le", "=": "eq", ">>": "gt", "<<": "lt"}[op],
                                      version]).returncode != 0:
                continue
            ok = True
            names.append(name)
        expect(ok, f"{os.path.basename(deb)} depends on {clause.strip()!r}, which apt cannot provide")
    return names


def main():
    build = os.path.abspath(sys.argv[1])
    with tempfile.TemporaryDirectory() as tmp:
        run(["cpack", "--config", os.path.join(build, "CPackConfig.cmake"), "-B", tmp], cwd=tmp)
        runtime = glob.glob(os.path.join(tmp, "hominglab_*_*.deb"))
        dev = glob.glob(os.path.join(tmp, "hominglab-dev_*_*.deb"))
        expect(len(runtime) == 1 and len(dev) == 1, f"expected two packages, got {os.listdir(tmp)}")
        deps = check_depends(runtime[0])
        for lib in ("libopencv-core406", "libtbb12", "libyaml-cpp0.7", "libsqlite3-0"):
            expect(lib in deps, f"hominglab does not depend on {lib} (found {deps})")
        version = run(["dpkg-deb", "-f", runtime[0], "Version"]).strip()
        check_depends(dev[0], {"hominglab": version})  # the runtime package is its sibling
        files = run(["dpkg-deb", "-c", runtime[0]])
        for f in ("./usr/bin/hominglab-cli", "./usr/share/man/man1/hominglab-cli.1.gz",
                  "./usr/share/bash-completion/completions/hominglab-cli",
                  "./usr/share/hominglab/datasets/lab-stereo/dataset.yaml",
                  "./usr/share/hominglab/presets/table-4.1.yaml"):
            expect(f in files, f"hominglab lacks {f}")
        if os.path.exists(os.path.join(build, "app", "python")):  # the Python module was built
            expect(re.search(r"\./usr/lib/python3/dist-packages/hominglab\.cpython-[^ ]*\.so$", files, re.M),
                   "hominglab lacks the Python module in /usr/lib/python3/dist-packages")
            expect("python3" in deps and "python3-numpy" in deps, f"the module's Python and numpy are not dependencies: {deps}")
        dev_files = run(["dpkg-deb", "-c", dev[0]])
        expect("/HomingLabConfig.cmake" in dev_files and "./usr/include/hominglab/dataset/load.h" in dev_files,
               "hominglab-dev lacks the CMake package or the headers")
        if re.search(r"\./usr/bin/hominglab$", files, re.M):  # the workbench was built
            expect("./usr/share/applications/hominglab.desktop" in files, "hominglab lacks its desktop file")
            expect("libqt6widgets6" in deps, "hominglab's workbench is packaged without depending on Qt")
        root = os.path.join(tmp, "root")
        run(["dpkg-deb", "-x", runtime[0], root])
        env = {k: v for k, v in os.environ.items() if not k.startswith("HOMINGLAB_")}
        env["XDG_CACHE_HOME"] = os.path.join(tmp, "cache")
        out = run([os.path.join(root, "usr", "bin", "hominglab-cli"), "info",
                   os.path.join(root, "usr", "share", "hominglab", "datasets", "lab-stereo")], cwd=tmp, env=env)
        expect(re.search(r"^snapshots +11$", out, re.M), f"the packaged CLI's info printed {out!r}")
    print("Debian packages: built, dependencies available, contents complete, programs run: ok")


if __name__ == "__main__":
    main()
