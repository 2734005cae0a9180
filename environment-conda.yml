# quadlib on macOS (Apple silicon or Intel) and Windows: pybullet from conda-forge, everything else by pip
# from environment.txt (the same pins as on Linux; its marker skips pybullet off Linux) and quadlib itself
# from this checkout (editable).
#
#   conda env create -f environment-conda.yml      # from the checkout's folder
#   conda activate quadlib
#
# NOT RUN HERE: the machines this course is built on cannot reach conda-forge. The file is written from
# the packages' published metadata (anaconda.org/conda-forge/pybullet/files, read 2026-12-17): pybullet 3.25,
# conda-forge's build of bullet3's 3.25 release (not the package PyPI calls pybullet 3.2.7),
# build 5 of October 2025 for CPython 3.12 on osx-arm64 (py312h3a599b7_5), osx-64 (py312hd3a3666_5) and
# win-64 (py312h3d6c809_5); 3.10 to 3.13 are published too.
# The pins of environment.txt publish wheels for macOS and Windows on CPython 3.12 (checked with
# `pip install --dry-run --only-binary=:all: --platform ...`: docs/platforms.md).
#
# Bit for bit: conda-forge compiles pybullet with its own compilers and flags (clang on macOS, MSVC on
# Windows; an Apple M-series CPU fuses multiply-adds), so expect `quadlib reproduce` to print DIFFERENT:
# the paper's chaotic gaits walk a little differently there. The course works the same; its checks
# compute their numbers on your machine (README "On macOS and Windows", docs/platforms.md).
name: quadlib
channels:
  - conda-forge
dependencies:
  - python=3.12
  - pybullet=3.25
  - pip
  - pip:
      - -r environment.txt
