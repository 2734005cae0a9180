"""What a student sees: each notebook's first slider, in JupyterLab, in a real (headless) browser.

One JupyterLab server (the pinned environment's, on 127.0.0.1 with a token) serves a copy of the
notebooks; Debian's ``chromium``, driven by playwright, opens each notebook, runs the cells its first
``explore(`` cell needs (those that define the names it uses, found by reading the code) and that
cell, then checks one view -- exactly one set of sliders and a figure -- and that the figure redraws
after a key press on a slider. The lab's kernels run with ``QUADLIB_STATIC_WIDGETS`` unset, so the
sliders are live widgets (the nbval run sets it: nbval keeps no widget state).

Without ``/usr/bin/chromium`` or playwright the browser test is skipped, unless
``QUADLIB_BROWSER_REQUIRED`` is set (CI sets it): then that is a failure. A notebook without an
``explore(`` cell is skipped, unless ``QUADLIB_LESSONS_COMPLETE`` is set: then it fails.
"""

from __future__ import annotations

import ast
import builtins
import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import nbformat
import pytest

from quadlib.course.widgets import STATIC_ENV

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]-*.ipynb"))
CHROMIUM = Path("/usr/bin/chromium")
BROWSER_REQUIRED_ENV = "QUADLIB_BROWSER_REQUIRED"  # set: no browser is a failure, not a skip (CI)
LESSONS_COMPLETE_ENV = "QUADLIB_LESSONS_COMPLETE"  # set: a notebook without a slider fails
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--disable-dev-shm-usage"]
LAB_START_S = 120       # the server answers within this, even on a busy machine
CELLS_RUN_S = 240       # the cells a slider needs, run in the lab's kernel
WIDGETS_SHOWN_S = 60    # the sliders and the figure appear after their cell ran
REDRAW_S = 10           # a key press redraws within this: 1.7-4.7 s measured at load 35 on 2 cores, ~1 s idle


# -- which cells a slider needs (read from the notebook, no kernel) ------------------------------------
def _bound(node) -> set:
    """Names a statement or expression binds where it stands (assignments, loops, imports, defs)."""
    if isinstance(node, ast.Name):
        return {node.id} if not isinstance(node.ctx, ast.Load) else set()
    if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
        return {node.name}
    if isinstance(node, (ast.Import, ast.ImportFrom)):
        return {(alias.asname or alias.name).split(".")[0] for alias in node.names}
    if isinstance(node, ast.arg):
        return {node.arg}
    return set()


def cell_names(source: str) -> tuple[set, set]:
    """(names a code cell defines, names it needs from earlier cells), IPython syntax allowed.

    Needed: names read at the cell's top level and not bound there, and
    the globals its functions read when called (``def draw(): return scale * 2`` needs ``scale``, even
    when the cell also sets it: a later cell may change it).
    """
    from IPython.core.inputtransformer2 import TransformerManager

    tree = ast.parse(TransformerManager().transform_cell(source))
    functions = [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))]
    inside = {id(n) for f in functions for n in ast.walk(f) if n is not f} | {id(a) for f in functions
                                                                          for a in ast.walk(f.args)}
    top = [n for n in ast.walk(tree) if id(n) not in inside]
    defined = set().union(*(_bound(n) for n in top))
    read = {n.id for n in top if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load)}
    globals_read = set()
    for f in functions:
        local = set().union(*(_bound(n) for n in ast.walk(f) if n is not f))
        globals_read |= {n.id for n in ast.walk(f) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load)} - local
    builtin = set(dir(builtins))
    return defined, ((read - defined) | globals_read) - builtin


def first_explore_cell(nb) -> int | None:
    """Index (among all cells) of the first code cell that calls ``explore(``, or None."""
    return next((i for i, cell in enumerate(nb.cells) if cell.cell_type == "code" and "explore(" in cell.source), None)


def cells_needed(nb, target: int) -> list[int]:
    """Indices of the code cells before ``target`` that define what it needs (transitively), then ``target``.

    Every earlier cell that defines a needed name is run, in the notebook's order, so each name ends
    with the value a run from the top gives it.
    """
    names = {i: cell_names(cell.source) for i, cell in enumerate(nb.cells[:target]) if cell.cell_type == "code"}
    needed = cell_names(nb.cells[target].source)[1]
    chosen = set()
    grew = True
    while grew:
        more = {i for i, (defined, _) in names.items() if i not in chosen and defined & needed}
        for i in more:
            needed |= names[i][1]
        chosen |= more
        grew = bool(more)
    return sorted(chosen | {target})


def test_a_slider_needs_the_cells_that_define_what_it_uses_and_no_others():
    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_code_cell("import numpy as np\nfrom quadlib.course.widgets import Slider, explore"),
        nbformat.v4.new_code_cell("slow = expensive()"),
        nbformat.v4.new_markdown_cell("explore( in prose is not a call"),
        nbformat.v4.new_code_cell("%matplotlib inline\nscale = 2.0\ndef draw(a):\n    return np.sin(a) * scale"),
        nbformat.v4.new_code_cell("scale = 3.0"),
        nbformat.v4.new_code_cell("explore(draw, {'a': Slider(0, 1, 0.1, 0.5)})"),
        nbformat.v4.new_code_cell("explore(draw, {})"),
    ])
    assert first_explore_cell(nb) == 5
    assert cells_needed(nb, 5) == [0, 3, 4, 5]  # not the slow cell 1; cell 4 sets the scale draw reads


def test_a_notebook_without_a_slider_has_no_explore_cell():
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x = 1"), nbformat.v4.new_markdown_cell("explore(")])
    assert first_explore_cell(nb) is None


# -- the lab and the browser ---------------------------------------------------------------------------
def _no_browser(reason: str):
    if os.environ.get(BROWSER_REQUIRED_ENV):
        pytest.fail(f"{reason}, and {BROWSER_REQUIRED_ENV} is set: the browser test must run here")
    pytest.skip(f"{reason}: the browser test needs Debian's chromium (apt-get install chromium) and playwright")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _lab_environment(root: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if k != STATIC_ENV}  # live widgets in the lab's kernels
    env.update(OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1",
               JUPYTER_RUNTIME_DIR=str(root / "runtime"), JUPYTER_CONFIG_DIR=str(root / "config"),
               IPYTHONDIR=str(root / "ipython"), MPLCONFIGDIR=str(root / "matplotlib"))
    # This environment's share/jupyter first (its python3 kernel), then the base interpreter's: a venv made
    # with --system-site-packages keeps the widgets' lab extension there, where Lab would not look.
    shares = [str(Path(prefix) / "share" / "jupyter") for prefix in dict.fromkeys((sys.prefix, sys.base_prefix))]
    env["JUPYTER_PATH"] = os.pathsep.join(shares + [p for p in [os.environ.get("JUPYTER_PATH")] if p])
    return env


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """A JupyterLab server on 127.0.0.1 serving a copy of notebooks/; yields (base URL, token)."""
    root = tmp_path_factory.mktemp("lab")
    shutil.copytree(REPO / "notebooks", root / "notebooks")
    port, token = _free_port(), secrets.token_hex(16)
    command = [sys.executable, "-m", "jupyter", "lab", "--allow-root", "--no-browser", "--ServerApp.ip=127.0.0.1",
               f"--ServerApp.port={port}", "--ServerApp.port_retries=0", f"--IdentityProvider.token={token}",
               f"--ServerApp.root_dir={root}", "--LabApp.expose_app_in_browser=True",
               f"--LabApp.workspaces_dir={root / 'workspaces'}", f"--LabApp.user_settings_dir={root / 'settings'}",
               "--LabApp.news_url=", "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"]
    log = (root / "lab.log").open("w")
    server = subprocess.Popen(command, cwd=root, env=_lab_environment(root), stdout=log, stderr=subprocess.STDOUT,
                              start_new_session=True)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + LAB_START_S
        while True:
            try:
                with urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=5) as reply:
                    json.load(reply)
                break
            except OSError:
                if server.poll() is not None or time.monotonic() > deadline:
                    pytest.fail(f"JupyterLab did not start: {(root / 'lab.log').read_text()[-2000:]}")
                time.sleep(0.5)
        yield base, token
    finally:
        server.send_signal(signal.SIGTERM)  # the server shuts its kernels down
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
            server.wait()
        log.close()


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    """Headless Debian chromium under playwright, a fresh profile; never a downloaded browser."""
    if not CHROMIUM.exists():
        _no_browser(f"{CHROMIUM} is missing")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        _no_browser("playwright is not installed")
    with sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(
            str(tmp_path_factory.mktemp("chromium-profile")), executable_path=str(CHROMIUM), headless=True,
            args=CHROMIUM_ARGS, viewport={"width": 1280, "height": 900})
        try:
            yield context
        finally:
            context.close()


# -- in the page -------------------------------------------------------------------------------------
RUN_CELLS_JS = """async (indices) => {
  const app = window.jupyterapp;
  const panel = app.shell.currentWidget;
  await panel.context.ready;
  await panel.sessionContext.ready;
  const notebook = panel.content;
  for (const i of indices) {
    notebook.activeCellIndex = i;
    await app.commands.execute('notebook:run-cell');
    const error = notebook.widgets[i].model.outputs.toJSON().find(o => o.output_type === 'error');
    if (error) return `cell ${i}: ${error.ename}: ${error.evalue}`;
  }
  notebook.activeCellIndex = indices[indices.length - 1];
  return null;
}"""
NOTEBOOK_OPEN_JS = """(name) => {
  const app = window.jupyterapp;
  const panel = app && app.shell.currentWidget;
  return !!(panel && panel.context && panel.context.path.endsWith(name) && panel.sessionContext.session
            && panel.sessionContext.session.kernel);
}"""
FIGURE = ".widget-output img"


def open_notebook(browser, base: str, token: str, path: Path):
    page = browser.new_page()
    page.goto(f"{base}/lab/workspaces/{path.stem}/tree/notebooks/{path.name}?reset&token={token}")
    page.wait_for_function(NOTEBOOK_OPEN_JS, arg=path.name, timeout=LAB_START_S * 1000)
    return page


def shut_down(page) -> None:
    page.evaluate("() => window.jupyterapp.shell.currentWidget.sessionContext.shutdown()")
    page.close()


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_the_first_slider_shows_one_view_and_redraws_when_a_key_moves_it(request, path):
    nb = nbformat.read(path, as_version=4)
    target = first_explore_cell(nb)
    if target is None:
        message = f"{path.name} has no explore( cell yet"
        if os.environ.get(LESSONS_COMPLETE_ENV):
            pytest.fail(f"{message}, and {LESSONS_COMPLETE_ENV} is set: every notebook has a slider")
        pytest.skip(message)
    browser = request.getfixturevalue("browser")  # first: without a browser, no server is started
    base, token = request.getfixturevalue("lab")
    started = time.monotonic()
    page = open_notebook(browser, base, token, path)
    opened = time.monotonic()
    try:
        error = page.evaluate(RUN_CELLS_JS, cells_needed(nb, target))
        assert error is None, f"{path.name}: running the cells its first slider needs failed: {error}"
        cell = page.locator(".jp-Notebook .jp-Cell").nth(target)
        cell.scroll_into_view_if_needed()
        sliders = cell.locator(".widget-slider")
        sliders.first.wait_for(state="visible", timeout=WIDGETS_SHOWN_S * 1000)
        cell.locator(FIGURE).first.wait_for(state="visible", timeout=WIDGETS_SHOWN_S * 1000)
        views = cell.locator(".jp-OutputArea-child:has(.widget-slider)")
        assert views.count() == 1, f"{path.name} cell {target}: {views.count()} sets of sliders, one expected"
        assert cell.locator(FIGURE).count() == 1, f"{path.name} cell {target}: {cell.locator(FIGURE).count()} figures"

        shown = time.monotonic()

        before = cell.locator(FIGURE).get_attribute("src")
        handle, readout = sliders.first.locator(".noUi-handle"), sliders.first.locator(".widget-readout")
        value = readout.inner_text()  # what the student reads (aria-valuenow is rounded)
        handle.focus()
        pressed = time.monotonic()
        at_max = handle.get_attribute("aria-valuenow") == handle.get_attribute("aria-valuemax")
        handle.press("ArrowLeft" if at_max else "ArrowRight")
        from playwright.sync_api import TimeoutError as PlaywrightTimeout

        try:
            page.wait_for_function("([cell, before]) => { const img = cell.querySelector('.widget-output img');"
                                   " return img && img.src !== before; }",
                                   arg=[cell.element_handle(), before], timeout=REDRAW_S * 1000)
        except PlaywrightTimeout:
            pytest.fail(f"{path.name} cell {target}: the figure did not change within {REDRAW_S} s of a key press "
                        f"on the slider (it reads {readout.inner_text()}, was {value})")
        redrawn = time.monotonic()
        assert readout.inner_text() != value, f"{path.name}: the key press did not move the slider"
        print(f"{path.name}: opened in {opened - started:.1f} s, cells {cells_needed(nb, target)} and the view "
              f"in {shown - opened:.1f} s, redrawn {redrawn - pressed:.2f} s after the key press")
    finally:
        shut_down(page)
