"""Load ffcore's pure-Python modules (reference, frames, truth, scenario) WITHOUT running
python/ffcore/__init__.py, which belongs to the C binding and may import the extension.

The directory python/ffcore is registered as a private package ``_ffcore_pure`` so that the
modules' relative imports (``from . import reference``) work whether or not the C extension is
built.  Usage: ``frames = load("frames")``.
"""
import importlib
import sys
import types
from pathlib import Path

PKG_DIR = Path(__file__).resolve().parents[2] / "python" / "ffcore"
PKG_NAME = "_ffcore_pure"


def load(name):
    if PKG_NAME not in sys.modules:
        pkg = types.ModuleType(PKG_NAME)
        pkg.__path__ = [str(PKG_DIR)]
        pkg.__package__ = PKG_NAME
        sys.modules[PKG_NAME] = pkg
    return importlib.import_module(PKG_NAME + "." + name)
