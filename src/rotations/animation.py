"""Animation players for the book: frames rendered at build time, played in the page.

``matplotlib``'s own ``to_jshtml`` links Font Awesome from a CDN; this player needs nothing from
the network. Frames are encoded as WebP data URIs at a modest resolution, and the book's shared
script (``rotplayer.js``, package data of ``rotations``: see ``rotations._web``) plays them.
Outside the book build (JupyterLab) the script is inlined in the output so the player still works.

matplotlib and Pillow are imported lazily.
"""

from __future__ import annotations

import base64
import html
import io
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._web import figure_html, frame_controls

#: The package script (``rotations._web``) that plays frame sequences in the page.
PLAYER_SCRIPT = "rotplayer.js"


def _data_uri(image: NDArray[np.uint8], quality: int) -> str:
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(image).save(buffer, format="WEBP", quality=quality, method=4)
    return "data:image/webp;base64," + base64.b64encode(buffer.getvalue()).decode("ascii")


@dataclass
class FramePlayer:
    """A sequence of images with Play/Pause and a frame slider.

    Parameters
    ----------
    frames : sequence of str
        Image data URIs, one per frame.
    alt : str
        Text alternative describing what the animation shows.
    fps : float
        Frames per second when playing.
    labels : sequence of str, optional
        Caption per frame, shown beside the slider.
    caption : str
        Caption shown under the player (HTML allowed).
    """

    frames: Sequence[str]
    alt: str
    caption: str = ""
    fps: float = 10.0
    labels: Sequence[str] | None = None

    def __post_init__(self) -> None:
        if not self.frames:
            raise ValueError("an animation needs at least one frame, got none")
        if not self.alt.strip():
            raise ValueError("an animation needs alt text describing it, got an empty string")
        if self.labels is not None and len(self.labels) != len(self.frames):
            raise ValueError(
                f"labels needs one entry per frame ({len(self.frames)}), got {len(self.labels)}"
            )

    @property
    def nbytes(self) -> int:
        """Size of the embedded frames, in bytes."""
        return sum(len(f) for f in self.frames)

    def to_html(self, *, inline_player: bool | None = None) -> str:
        data = {"frames": list(self.frames), "fps": self.fps}
        if self.labels is not None:
            data["labels"] = list(self.labels)
        alt = html.escape(self.alt, quote=True)
        return figure_html(
            "rot-player",
            content=[f'<img src="{self.frames[0]}" alt="{alt}">'],
            controls=frame_controls(len(self.frames), self.labels),
            data=data,
            caption=self.caption,
            script=PLAYER_SCRIPT,
            inline=inline_player,
        )

    def _repr_html_(self) -> str:
        return self.to_html()


def figure_frames(
    fig: Any,
    update: Callable[[int], Any],
    n_frames: int,
    *,
    dpi: float = 80,
    quality: int = 80,
) -> list[str]:
    """Render ``n_frames`` of a matplotlib figure, calling ``update(i)`` before frame ``i``."""
    import matplotlib.pyplot as plt

    fig.set_dpi(dpi)
    frames = []
    for i in range(n_frames):
        update(i)
        fig.canvas.draw()  # the Agg canvas: its RGBA buffer is the frame
        frames.append(_data_uri(np.asarray(fig.canvas.buffer_rgba())[..., :3], quality))
    plt.close(fig)
    return frames


def animate_figure(
    fig: Any,
    update: Callable[[int], Any],
    n_frames: int,
    *,
    alt: str,
    caption: str = "",
    fps: float = 10.0,
    labels: Sequence[str] | None = None,
    dpi: float = 80,
) -> FramePlayer:
    """A :class:`FramePlayer` of a matplotlib figure animated by ``update(i)``."""
    frames = figure_frames(fig, update, n_frames, dpi=dpi)
    return FramePlayer(frames, alt=alt, caption=caption, fps=fps, labels=labels)


def animate_scene(
    scene: Any,
    *,
    alt: str,
    caption: str = "",
    window_size: tuple[int, int] = (480, 320),
    quality: int = 75,
    labels: Sequence[str] | None = None,
) -> FramePlayer:
    """Render every frame of an animated :class:`rotations.scenes.Scene` off screen with pyvista."""
    frames = [
        _data_uri(scene.screenshot(i, window_size=window_size), quality)
        for i in range(scene.frame_count)
    ]
    return FramePlayer(
        frames, alt=alt, caption=caption, fps=scene.fps, labels=labels or scene.frame_labels
    )
