"""Build of the ffcore Python package.

Metadata lives in pyproject.toml; this file only adds the CFFI extension
``ffcore._ffcore_cffi``, which compiles c/src/*.c itself with a generated
ff_config.h (defaults from CMakeLists.txt; see python/ffcore/_build_ffi.py).
"""

from setuptools import setup

setup(cffi_modules=["python/ffcore/_build_ffi.py:ffibuilder"])
