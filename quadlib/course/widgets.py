"""Sliders over a figure, and the same figure without them where widgets cannot run.

``explore(draw, controls)`` shows ``draw(**values)`` under one ipywidgets control per entry of
``controls`` and redraws it when a control moves; it displays them itself and returns None, so a
notebook cell ending in ``explore(...)`` shows the sliders once. Where widgets cannot run -- ipywidgets not
installed, or ``QUADLIB_STATIC_WIDGETS`` set (the test run of the notebooks sets it, as nbval and a
static viewer keep no widget state) -- it shows ``draw(**defaults)`` once, a static figure.

``draw`` returns what to show: a matplotlib ``Figure`` (closed after it is shown), GIF or PNG
bytes (shown as an image), or anything ``IPython.display.display`` knows. The callbacks
themselves live in the library (``quadlib.viz`` and the course's modules), so they are tested
without a browser.
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass
from typing import Any, Callable

STATIC_ENV = "QUADLIB_STATIC_WIDGETS"


@dataclass(frozen=True)
class Slider:
    """A number between ``low`` and ``high`` in steps of ``step``, starting at ``value``."""

    low: float
    high: float
    step: float
    value: float
    label: str | None = None
    integer: bool = False

    def widget(self, name: str):
        import ipywidgets

        kind = ipywidgets.IntSlider if self.integer else ipywidgets.FloatSlider
        return kind(min=self.low, max=self.high, step=self.step, value=self.value,
                    description=self.label or name, continuous_update=False,
                    style={"description_width": "initial"})


@dataclass(frozen=True)
class Choice:
    """One of ``options`` (a list of values, or of (label, value) pairs), starting at ``value``."""

    options: tuple
    value: Any
    label: str | None = None

    def widget(self, name: str):
        import ipywidgets

        return ipywidgets.Dropdown(options=list(self.options), value=self.value,
                                   description=self.label or name, style={"description_width": "initial"})


def defaults(controls: dict) -> dict:
    """The starting value of every control, by name."""
    return {name: control.value for name, control in controls.items()}


def widgets_available() -> bool:
    """True when ipywidgets imports and the static mode is not asked for."""
    if os.environ.get(STATIC_ENV):
        return False
    try:
        import ipywidgets  # noqa: F401
    except ImportError:
        return False
    return True


def show(thing) -> None:
    """Display what a ``draw`` callback returned (figure, GIF/PNG bytes, or any displayable).

    A matplotlib figure is shown as PNG bytes, drawn here: IPython shows a bare ``Figure`` as an image
    only once pyplot has drawn something in the kernel (that registers the inline backend's
    formatter), so without it the slider cell of a fresh kernel would show ``<Figure ...>`` text.
    """
    from IPython.display import Image, display

    if type(thing).__name__ == "Figure" and type(thing).__module__.startswith("matplotlib"):
        import matplotlib.pyplot as plt

        buffer = io.BytesIO()
        thing.savefig(buffer, format="png", bbox_inches="tight")
        plt.close(thing)
        thing = buffer.getvalue()
    if isinstance(thing, (bytes, bytearray)):
        display(Image(data=bytes(thing)))
        return
    display(thing)


def explore(draw: Callable[..., Any], controls: dict, *, static: bool | None = None):
    """Display sliders (``controls``: name -> ``Slider``/``Choice``) over ``draw(**values)``, or its static figure.

    Returns None in both modes: the box is displayed here, and a returned widget would be displayed
    a second time by the notebook as the cell's value.
    """
    live = widgets_available() if static is None else not static
    if not live:
        show(draw(**defaults(controls)))
        return None
    import ipywidgets
    from IPython.display import display

    inputs = {name: control.widget(name) for name, control in controls.items()}
    out = ipywidgets.Output()

    def redraw(_change=None):
        with out:
            out.clear_output(wait=True)
            show(draw(**{name: w.value for name, w in inputs.items()}))

    for w in inputs.values():
        w.observe(redraw, names="value")
    box = ipywidgets.VBox([ipywidgets.HBox(list(inputs.values()), layout=ipywidgets.Layout(flex_flow="row wrap")),
                           out])
    redraw()
    display(box)
    return None
