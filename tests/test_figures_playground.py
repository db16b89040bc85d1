"""The playground's legend: colour names and the ring each slider turns."""

from __future__ import annotations

import pytest

from rotations.figures._style import AXIS_COLORS, color_name
from rotations.figures.gimbal import RIG_COLORS
from rotations.figures.playground import ring_legend


@pytest.mark.parametrize(("color", "name"), [
    ("#ff0000", "red"), ("#00ff00", "green"), ("#0000ff", "blue"), ("#ffff00", "yellow"),
    ("#ff8000", "orange"), ("#808080", "grey"), ("#ffffff", "grey"), ("#800080", "purple"),
    ("#1a1a1a", "black"), ((0.1, 0.1, 0.1), "black"), ("#6a51a3", "purple"), ("#4c72b0", "blue"),
])  # fmt: skip
def test_color_name(color, name):
    assert color_name(color) == name


def test_axis_colours_have_their_names():
    assert [color_name(AXIS_COLORS[a]) for a in "xyz"] == ["red", "green", "blue"]


def test_legend_lists_every_part_with_its_slider():
    rows = ring_legend()
    assert [r["part"] for r in rows] == ["stand", "outer ring", "middle ring", "inner ring",
                                         "aircraft"]
    assert [r["slider"] for r in rows[1:4]] == ["yaw", "pitch", "roll"]
    assert {r["colour"] for r in rows} == {color_name(c) for c in RIG_COLORS.values()}
    # each ring's rest axis is named, in the colour of that axis
    for row, axis in zip(rows[1:4], "zyx", strict=True):
        assert f"({axis} at rest)" in row["turns about"]
        assert row["colour"] == color_name(AXIS_COLORS[axis])
