#!/usr/bin/python3
"""HomingLab installed as a user installs it, and used from outside the source tree.

1. `cmake --install BUILD --prefix TMP/prefix` (both components).
2. From TMP (not the source tree, no HOMINGLAB_SOURCE_ROOT): the installed hominglab-cli
   describes and homes on the installed sample; its manual pages render; its bash completion
   completes; the desktop file is valid; the installed workbench opens the sample offscreen and
   saves a screenshot (when the GUI was built); the installed Python module imports and gives
   the CLI's vector (when it was built).
3. The consumer project (tests/install/consumer) configures against the prefix with
   find_package(HomingLab), compiles every installed header and computes the same homing vector
   as the CLI.

usage: check_install.py BUILD_DIR SOURCE_ROOT
"""
import gzip
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile


def run(cmd, cwd, env=None, check=True):
    p = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if check and p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}:\n{p.stdout}")
    return p


def expect(cond, what):
    if not cond:
        sys.exit(f"FAIL: {what}")


def complete(script, words, cwd):
    """COMPREPLY of the installed completion for the words typed so far (last one partial)."""
    line = " ".join(f"'{w}'" for w in words)
    prog = (f"source '{script}'; COMP_WORDS=({line}); COMP_CWORD={len(words) - 1}; "
            "_hominglab_cli; printf '%s\\n' \"${COMPREPLY[@]}\"")
    return run(["bash", "-c", prog], cwd).stdout.split()


def main():
    build, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    env = {k: v for k, v in os.environ.items() if not k.startswith("HOMINGLAB_")}
    with tempfile.TemporaryDirectory() as tmp:
        env["XDG_CACHE_HOME"] = os.path.join(tmp, "cache")
        env["XDG_CONFIG_HOME"] = os.path.join(tmp, "config")
        prefix = os.path.join(tmp, "prefix")
        run(["cmake", "--install", build, "--prefix", prefix], tmp)
        cli = os.path.join(prefix, "bin", "hominglab-cli")
        sample = os.path.join(prefix, "share", "hominglab", "datasets", "lab-stereo")
        expect(os.path.isfile(os.path.join(prefix, "share", "hominglab", "presets", "table-4.1.yaml")),
               "the presets are not under share/hominglab/presets")
        expect(not os.path.exists(os.path.join(prefix, "include", "dataset")),
               "a header folder landed in include/ itself")

        # The installed CLI, away from the source tree.
        out = run([cli, "--version"], tmp, env).stdout
        expect(out.startswith("hominglab-cli "), f"--version printed {out!r}")
        run([cli, "info", sample], tmp, env)
        home = json.loads(run([cli, "home", sample, "--home", "home", "--current", "g_0_0", "--method", "alv",
                               "--json"], tmp, env).stdout)
        cli_dir = home["methods"][0]["direction_deg"]

        # Manual pages: one per command, each rendering without warnings.
        man = os.path.join(prefix, "share", "man", "man1")
        commands = re.findall(r"^  (\S+)\s", run([cli, "--help"], tmp, env).stdout, re.M)
        expect(len(commands) >= 10, f"--help lists {commands}")
        for c in commands:
            page = os.path.join(man, f"hominglab-cli-{c}.1.gz")
            expect(os.path.isfile(page), f"no manual page {page}")
        field_page = gzip.open(os.path.join(man, "hominglab-cli-field.1.gz"), "rt").read()
        expect("\\-\\-home" in field_page, "hominglab-cli-field(1) does not list --home")
        if shutil.which("man"):
            r = run(["man", "--warnings", "-l", os.path.join(man, "hominglab-cli-field.1.gz")], tmp,
                    dict(env, MANWIDTH="100", LC_ALL="C.UTF-8"))
            expect("--rr-radius" in r.stdout, "man -l of hominglab-cli-field(1) lacks --rr-radius")
            expect("warning" not in r.stdout.lower(), f"man --warnings reported:\n{r.stdout[:400]}")

        # Bash completion: commands, experiment names and a command's flags.
        script = os.path.join(prefix, "share", "bash-completion", "completions", "hominglab-cli")
        expect(complete(script, ["hominglab-cli", "fi"], tmp) == ["field"], "completion of 'fi'")
        expect("omni-structure" in complete(script, ["hominglab-cli", "experiment", "om"], tmp),
               "completion of experiment names")
        expect("--rr-radius" in complete(script, ["hominglab-cli", "field", "--rr"], tmp), "completion of flags")

        # The workbench, when built: desktop file and icons, and it opens the installed sample.
        gui = os.path.join(prefix, "bin", "hominglab")
        if os.path.exists(gui):
            desktop = os.path.join(prefix, "share", "applications", "hominglab.desktop")
            run(["desktop-file-validate", desktop], tmp)
            for icon in ("icons/hicolor/scalable/apps/hominglab.svg", "icons/hicolor/256x256/apps/hominglab.png"):
                expect(os.path.isfile(os.path.join(prefix, "share", icon)), f"no {icon}")
            shot = os.path.join(tmp, "gui.png")
            run([gui, sample, "--screenshot", shot], tmp, dict(env, QT_QPA_PLATFORM="offscreen"))
            expect(os.path.getsize(shot) > 10000, "the installed workbench's screenshot is empty")

        # The Python module, installed where Debian's python3 looks (dist-packages under the prefix).
        site = os.path.join(prefix, "lib", "python3", "dist-packages")
        if os.path.isdir(os.path.join(build, "app", "python")):  # the module was built
            expect(os.path.isdir(site), f"the Python module is not installed in {site}")
            prog = ("import hominglab as hl; ds = hl.load_dataset(%r); "
                    "v = hl.home_vector(ds, 'home', 'g_0_0', method='alv'); print(v.status, v.direction_deg)" % sample)
            out = run(["/usr/bin/python3", "-c", prog], tmp, dict(env, PYTHONPATH=site)).stdout.split()
            expect(out[0] == "ok" and abs(float(out[1]) - cli_dir) < 1e-9, f"the installed module printed {out}")

        # A project of its own against the installed CMake package.
        consumer = os.path.join(tmp, "consumer-build")
        run(["cmake", "-S", os.path.join(root, "tests", "install", "consumer"), "-B", consumer, "-G", "Ninja",
             f"-DCMAKE_PREFIX_PATH={prefix}", "-DCMAKE_BUILD_TYPE=Release"], tmp, env)
        run(["cmake", "--build", consumer, "-j", "2"], tmp, env)
        out = run([os.path.join(consumer, "consumer"), sample, "home", "g_0_0", "alv"], tmp, env).stdout
        m = re.search(r"^direction_deg (\S+)$", out, re.M)
        expect(m is not None, f"consumer printed {out!r}")
        expect(abs(float(m.group(1)) - cli_dir) < 1e-3,
               f"consumer's direction {m.group(1)} differs from the CLI's {cli_dir}")
    print("install, installed CLI and GUI, manual pages, completion and the consumer project: ok")


if __name__ == "__main__":
    main()
