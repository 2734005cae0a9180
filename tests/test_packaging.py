"""The package ships everything a wheel install needs (not only an editable one)."""

import re
import shutil
import subprocess
import sys
import tomllib
import zipfile
from importlib import resources
from pathlib import Path

import pytest

import quadlib

ROOT = Path(__file__).resolve().parents[1]
CODE = ROOT / "quadlib"
DATA = ROOT / "data"


def _files(folder: Path):
    """Every file under ``folder`` (not following the quadlib/data link), without caches."""
    return [p for p in folder.rglob("*") if p.is_file() and "__pycache__" not in p.parts
            and not (folder == CODE and p.relative_to(CODE).parts[0] == "data")]


def test_every_code_folder_is_a_package_that_setup_finds():
    folders = {p.parent for p in _files(CODE) if p.suffix == ".py"}
    missing = sorted(str(f.relative_to(ROOT)) for f in folders if not (f / "__init__.py").is_file())
    assert not missing, f"add an __init__.py to {missing}: setup.py finds packages by it"


def test_the_version_has_one_source():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "version" not in project["project"] and "version" in project["project"]["dynamic"]
    assert project["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "quadlib.__version__"}
    assert re.fullmatch(r"\d+\.\d+\.\d+", quadlib.__version__)


def test_data_files_are_reachable_as_package_resources():
    data = resources.files("quadlib.data")
    assert data.joinpath("gaits.json").is_file()
    assert data.joinpath("quadruped.urdf").is_file()
    assert data.joinpath("evolved").is_dir() and data.joinpath("results").is_dir()


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> zipfile.ZipFile:
    """A wheel built from a copy of this tree (a stale build/ folder here cannot leak into it)."""
    tree = tmp_path_factory.mktemp("tree") / "quadlib"
    shutil.copytree(ROOT, tree, symlinks=True, ignore=shutil.ignore_patterns(
        ".git", "build", "dist", "*.egg-info", "__pycache__", ".*_cache", ".ipynb_checkpoints", "out"))
    out = tmp_path_factory.mktemp("wheel")
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation",
                            "--no-index", str(tree), "-w", str(out)], capture_output=True, text=True, timeout=600)
    assert build.returncode == 0, "the wheel did not build (setuptools pinned in environment.txt?):\n" + build.stderr
    (path,) = out.glob("quadlib-*.whl")
    return zipfile.ZipFile(path)


def test_the_wheel_carries_every_module_and_py_typed(wheel):
    names = set(wheel.namelist())
    expected = {"quadlib/" + p.relative_to(CODE).as_posix() for p in _files(CODE) if p.suffix == ".py"}
    assert not expected - names, f"missing from the wheel: {sorted(expected - names)}"
    assert "quadlib/py.typed" in names


def test_the_wheel_carries_every_file_under_data(wheel):
    names = set(wheel.namelist())
    expected = {"quadlib/data/" + p.relative_to(DATA).as_posix() for p in _files(DATA)}
    assert not expected - names, f"missing from the wheel: {sorted(expected - names)}"


def test_the_wheel_has_the_license_and_the_one_version(wheel):
    metadata = wheel.read(f"quadlib-{quadlib.__version__}.dist-info/METADATA").decode()
    assert f"\nVersion: {quadlib.__version__}\n" in metadata
    assert "\nLicense-Expression: MIT\n" in metadata
    assert f"quadlib-{quadlib.__version__}.dist-info/licenses/LICENSE" in wheel.namelist()
