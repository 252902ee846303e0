"""IceLattice styles for LAMMPS's Python module (Debian's python3-lammps).

    from lammps import lammps
    import icelattice
    lmp = lammps()
    icelattice.register(lmp)          # bond_style ice/brittle, compute ice/cracks, ...
    lmp.file("in.uniaxial")

register() loads build/icelatticeplugin.so (or the path in $ICELATTICE_PLUGIN, or the
`plugin` argument) into the process and inserts the IceLattice styles into the running
LAMMPS instance. The plugin must have been built against the same LAMMPS as the
Python module's liblammps. LAMMPS's `clear` command drops the styles: call
register() again after it.
"""
import ctypes
import os

_HERE = os.path.dirname(os.path.abspath(__file__))
_lib = None


def plugin_path(plugin=None):
    """The icelatticeplugin.so that register() loads."""
    candidates = [plugin, os.environ.get("ICELATTICE_PLUGIN"),
                  os.path.join(_HERE, "..", "build", "icelatticeplugin.so"),
                  os.path.join(_HERE, "icelatticeplugin.so")]
    for c in candidates:
        if c and os.path.isfile(c):
            return os.path.abspath(c)
    raise FileNotFoundError("icelatticeplugin.so not found: build IceLattice "
                            "(cmake -S . -B build && cmake --build build) or set ICELATTICE_PLUGIN")


def register(lmp, plugin=None):
    """Register every IceLattice style in the lammps.lammps() instance `lmp`."""
    global _lib
    if _lib is None:
        _lib = ctypes.CDLL(plugin_path(plugin), mode=ctypes.RTLD_GLOBAL)
        _lib.icelattice_register_handle.argtypes = [ctypes.c_void_p]
        _lib.icelattice_register_handle.restype = None
    _lib.icelattice_register_handle(lmp.lmp)
    return lmp
