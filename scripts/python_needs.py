"""The third-party modules Hooke's Python tools use, imported so that a missing one is named with
what to install, for whichever python3 runs the tool (Debian's /usr/bin/python3 has them all
after scripts/install-deps.sh; a pyenv or venv interpreter may not).

    sys.path.insert(0, <the repository's scripts folder>)
    from python_needs import need
    np = need("numpy")
"""
import importlib
import os
import sys

# module: (Debian package, pip package)
PACKAGES = {
    "numpy": ("python3-numpy", "numpy"),
    "matplotlib": ("python3-matplotlib", "matplotlib"),
    "mpl_toolkits": ("python3-matplotlib", "matplotlib"),
    "vtk": ("python3-vtk9", "vtk"),
}


def need(module):
    """`module` imported, or the tool ends saying which package provides it."""
    try:
        return importlib.import_module(module)
    except ImportError as e:
        top = module.split(".")[0]
        debian, pip = PACKAGES[top]
        sys.exit(f"{os.path.basename(sys.argv[0])} needs the Python module '{top}', which "
                 f"{sys.executable} cannot import ({e}). Install it with: apt-get install "
                 f"{debian} (for /usr/bin/python3, as scripts/install-deps.sh does), or "
                 f"{sys.executable} -m pip install {pip}")
