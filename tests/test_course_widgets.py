"""The notebooks' sliders: live controls that redraw, or one static figure where widgets cannot run."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from quadlib.course import widgets  # noqa: E402
from quadlib.course.selfcheck import yours_or_reference  # noqa: E402

CONTROLS = {"amplitude": widgets.Slider(0.0, 90.0, 5.0, 30.0), "leg": widgets.Choice(("LF", "RH"), "RH")}


def recorder():
    calls = []

    def draw(amplitude, leg):
        calls.append((amplitude, leg))
        figure, axes = plt.subplots()
        axes.plot([0, amplitude])
        return figure

    return draw, calls


def test_the_static_mode_draws_once_with_the_default_values():
    draw, calls = recorder()
    assert widgets.explore(draw, CONTROLS, static=True) is None
    assert calls == [(30.0, "RH")]


def test_the_environment_variable_asks_for_the_static_mode(monkeypatch):
    monkeypatch.setenv(widgets.STATIC_ENV, "1")
    assert not widgets.widgets_available()
    monkeypatch.delenv(widgets.STATIC_ENV)
    assert widgets.widgets_available()


def live_explore(monkeypatch, draw):
    """``explore`` in the live mode; what it returned and the widgets it displayed (figures aside)."""
    import ipywidgets

    monkeypatch.delenv(widgets.STATIC_ENV, raising=False)
    shown = []
    monkeypatch.setattr("IPython.display.display", lambda thing: shown.append(thing))
    returned = widgets.explore(draw, CONTROLS)
    return returned, [thing for thing in shown if isinstance(thing, ipywidgets.Widget)]


def test_the_live_mode_displays_its_sliders_once_and_returns_nothing_to_display_again(monkeypatch):
    returned, displayed = live_explore(monkeypatch, recorder()[0])
    assert returned is None  # a cell ending in explore(...) adds no second copy
    (box,) = displayed
    assert [w.description for w in box.children[0].children] == ["amplitude", "leg"]


def test_the_live_mode_draws_the_defaults_then_redraws_when_a_control_moves(monkeypatch):
    draw, calls = recorder()
    _, (box,) = live_explore(monkeypatch, draw)
    slider, choice = box.children[0].children
    slider.value = 45.0
    choice.value = "LF"
    assert calls == [(30.0, "RH"), (45.0, "RH"), (45.0, "LF")]


def test_a_bare_figure_is_shown_as_a_png_image_even_before_pyplot_drew_anything(monkeypatch):
    from matplotlib.figure import Figure

    shown = []
    monkeypatch.setattr("IPython.display.display", lambda thing: shown.append(thing))
    figure = Figure()
    figure.add_subplot().plot([0, 1])
    widgets.show(figure)
    (image,) = shown
    assert type(image).__name__ == "Image" and image.data[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_pyplot_figure_is_closed_once_shown(monkeypatch):
    monkeypatch.setattr("IPython.display.display", lambda thing: None)
    figure, _ = plt.subplots()
    widgets.show(figure)
    assert not plt.fignum_exists(figure.number)


def test_gif_bytes_are_shown_as_an_image(monkeypatch):
    shown = []
    monkeypatch.setattr("IPython.display.display", lambda thing: shown.append(thing))
    widgets.show(b"GIF89a")
    assert type(shown[0]).__name__ == "Image"


def test_an_unfinished_exercise_falls_back_to_the_reference_and_says_so(capsys):
    def unfinished(x):
        ...

    chosen = yours_or_reference("square", unfinished, "reference", lambda fn: fn(3) == 9)
    assert chosen == "reference"
    assert "reference implementation" in capsys.readouterr().out


def test_a_finished_exercise_is_used(capsys):
    def square(x):
        return x * x

    assert yours_or_reference("square", square, "reference", lambda fn: fn(3) == 9) is square
    assert "your implementation" in capsys.readouterr().out


def test_a_crashing_exercise_falls_back_without_raising():
    def broken(x):
        raise ZeroDivisionError

    assert yours_or_reference("square", broken, "reference", lambda fn: fn(3) == 9) == "reference"


def test_require_is_silent_when_the_check_passes(capsys):
    from quadlib.course.selfcheck import require

    def check(fn):
        print("all checks passed")
        return fn(3) == 9

    require(check, lambda x: x * x)
    assert capsys.readouterr().out == ""


def test_require_raises_with_the_checks_report_when_it_fails():
    import pytest

    from quadlib.course.selfcheck import require

    def check(fn):
        print("square: not yet. - square(3) should be 9")
        return fn(3) == 9

    with pytest.raises(AssertionError, match="square\\(3\\) should be 9"):
        require(check, lambda x: x + 1)
