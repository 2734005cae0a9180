"""Which packages and files the wheel carries: found rather than listed, so none can be forgotten.

Everything else (metadata, dependencies, the version) is in pyproject.toml.
The code: every folder under quadlib/ with an ``__init__.py``, and ``py.typed``. The data:
the top-level data/ folder ships inside the package as ``quadlib.data`` (``importlib.resources``
finds the gaits, the URDF, the saved results and the media there, in a wheel and in an editable
install); its sub-folders (evolved/, results/, media/) are namespace packages under it, and
every file in them ships.
"""

from setuptools import find_namespace_packages, find_packages, setup

CODE = find_packages(include=["quadlib", "quadlib.*"], exclude=["quadlib.data", "quadlib.data.*"])
DATA = ["quadlib.data"] + ["quadlib.data." + name
                           for name in find_namespace_packages(where="data", exclude=["*__pycache__*"])]

setup(packages=CODE + DATA, package_dir={"quadlib.data": "data"},
      package_data={"quadlib": ["py.typed"], **{name: ["*"] for name in DATA}},
      exclude_package_data={name: ["*.pyc"] for name in DATA})
