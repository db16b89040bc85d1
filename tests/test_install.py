"""The package works from a plain (non-editable) install: its scripts are package data.

The test copies the package's source to a temporary folder, installs it with pip into a fresh
virtual environment (no network: no dependencies, no build isolation, no index), and builds a
scene and a frame player there, with their scripts inlined as in JupyterLab. The new
environment sees this one's packages (numpy, pyvista) through a plain path entry, whose own
``.pth`` files, the editable install of ``rotations`` among them, Python does not process.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import sysconfig
import textwrap
from pathlib import Path

import rotations
from rotations._web import script_names

ROOT = Path(__file__).resolve().parents[1]

CHECK = textwrap.dedent(
    """
    import json, sys
    from pathlib import Path

    import numpy as np

    import rotations as rt
    from rotations._web import script_names, script_text
    from rotations.animation import FramePlayer
    from rotations.scenes import Scene

    scene = Scene(alt="a turning segment")
    scene.add_lines(np.eye(3), [[0, 1], [1, 2]], name="segment")
    scene.animate({"segment": rt.quaternion_from_axis_angle([0, 0, 1], np.linspace(0, 1, 3))})
    html = scene.to_html(inline_viewer=True, still=False)
    player = FramePlayer(["data:image/webp;base64,AA=="], alt="one frame").to_html(
        inline_player=True
    )
    print(json.dumps({
        "file": rt.__file__,
        "scripts": script_names(),
        "viewer_inlined": script_text("rotviewer.js") in html,
        "player_inlined": script_text("rotplayer.js") in player,
        "frames": scene.frame_count,
    }))
    """
)


def _copy_source(target: Path) -> None:
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, target / name)
    shutil.copytree(
        ROOT / "src",
        target / "src",
        ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info"),
    )


def test_non_editable_install_finds_its_scripts_and_builds_a_scene(tmp_path):
    source = tmp_path / "source"
    source.mkdir()
    _copy_source(source)
    env = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(env)], check=True)
    purelib = Path(sysconfig.get_path("purelib", vars={"base": str(env), "platbase": str(env)}))
    assert purelib.is_dir(), purelib
    (purelib / "test_env_packages.pth").write_text(sysconfig.get_path("purelib") + "\n")
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-index",
         "--no-build-isolation", "--disable-pip-version-check", "--target", str(purelib),
         str(source)],
        check=True,
        cwd=tmp_path,
    )  # fmt: skip
    python = env / ("Scripts" if sys.platform == "win32" else "bin") / "python"
    done = subprocess.run([str(python), "-c", CHECK], capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    installed = Path(result["file"]).resolve()
    assert installed.is_relative_to(purelib.resolve()), installed
    assert not installed.is_relative_to(Path(rotations.__file__).resolve().parents[2])
    assert result["scripts"] == script_names()
    assert {"rotviewer.js", "rotplayer.js"} <= set(result["scripts"])
    assert result["viewer_inlined"] and result["player_inlined"]
    assert result["frames"] == 3


def test_scripts_live_in_the_package_only():
    # One copy of each script: the package's, which the site serves too (book/_ext/rotbook.py).
    strays = sorted(p.name for p in (ROOT / "book" / "_static").glob("*.js"))
    assert not strays, (
        f"scripts belong in src/rotations/_static/ (package data), found in book/_static: {strays}"
    )
    names = script_names()
    assert {"rotviewer.js", "rotplayer.js", "rotplayground.js"} <= set(names)
