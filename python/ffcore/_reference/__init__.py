"""The parts of ffcore.reference, the independent numpy/scipy oracle, one subject per module.

Import them through :mod:`ffcore.reference`, which gathers every name.  These modules import
only each other (relatively), the standard library, numpy and scipy (osqp lazily), never the
rest of ffcore: tests/python/test_reference.py loads them by file path with nothing from the
package, and tests/python/test_imports.py checks their imports.
"""
