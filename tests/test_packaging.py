"""The package ships everything a wheel install needs (not only an editable one)."""

import tomllib
from importlib import resources
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_every_subpackage_is_listed_in_pyproject():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    listed = set(config["tool"]["setuptools"]["packages"])
    found = {"quadlib." + ".".join(p.parent.relative_to(ROOT / "quadlib").parts)
             for p in (ROOT / "quadlib").rglob("__init__.py") if p.parent != ROOT / "quadlib"}
    missing = found - listed
    assert not missing, f"add {sorted(missing)} to [tool.setuptools] packages in pyproject.toml"


def test_data_files_are_reachable_as_package_resources():
    data = resources.files("quadlib.data")
    assert data.joinpath("gaits.json").is_file()
    assert data.joinpath("quadruped.urdf").is_file()
