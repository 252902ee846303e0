#!/usr/bin/python3
"""Run another LAMMPS ($ICE_TEST_LMP, e.g. a 4 Feb 2025 build) like lmp_ice: the same
command line (-in FILE, -var ..., -log ...), with `plugin load $ICE_TEST_PLUGIN` before the
input file. The test suite uses it when configured with -DICELATTICE_TEST_LMP=... .
The process is replaced by LAMMPS (exec), so it works under mpirun too."""
import hashlib
import os
import sys
import tempfile

lmp = os.environ["ICE_TEST_LMP"]
plugin = os.environ["ICE_TEST_PLUGIN"]
args = sys.argv[1:]
if "-in" not in args or args.index("-in") + 1 >= len(args):
    sys.exit("lmp_with_plugin.py: no -in FILE given")
i = args.index("-in") + 1
infile = os.path.abspath(args[i])
text = f"plugin load {plugin}\ninclude {infile}\n"
d = os.path.join(tempfile.gettempdir(), "icelattice-wrap")
os.makedirs(d, exist_ok=True)
wrap = os.path.join(d, hashlib.sha1(text.encode()).hexdigest() + ".in")
if not os.path.exists(wrap):
    tmp = f"{wrap}.{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, wrap)
args[i] = wrap
env = dict(os.environ)
env["LD_LIBRARY_PATH"] = os.path.dirname(lmp) + ":" + env.get("LD_LIBRARY_PATH", "")
os.execve(lmp, [lmp] + args, env)
