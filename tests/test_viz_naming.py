"""Notebook 05's naming-tolerance slider: the name follows the tolerance, the picture shows each pattern's error."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from quadlib.analysis.phases import GaitName  # noqa: E402
from quadlib.viz.naming import NamingTolerance, name_at  # noqa: E402

TROT_LIKE = {"pronk": 170.0, "pace": 160.0, "trot": 42.0, "bound": 150.0}


def test_the_nearest_pattern_names_the_gait_when_it_is_within_the_tolerance():
    assert name_at(TROT_LIKE, 45) == "trot"
    assert name_at(TROT_LIKE, 42) == "trot"


def test_a_tolerance_below_the_nearest_error_gives_none():
    assert name_at(TROT_LIKE, 40) == "none"


def test_the_figure_has_one_panel_per_gait_titled_with_the_name():
    view = NamingTolerance({"trot": GaitName("trot", "trot", TROT_LIKE, ()),
                            "still": GaitName("none", "trot", TROT_LIKE, ("RH barely moves at ...",))})
    figure = view(tolerance=30)
    titles = [ax.get_title() for ax in figure.axes]
    plt.close(figure)
    assert titles[0] == "trot: phases say none"
    assert titles[1].startswith("still: phases say none (but a leg")
    assert view.names(50) == {"trot": "trot", "still": "trot"}
