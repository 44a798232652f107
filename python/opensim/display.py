"""Inline display in Jupyter: videos embedded as data URLs, images as PNG."""
import base64
import os
import tempfile
from pathlib import Path


def image_png(image):
    """The PNG bytes of an opensim.Image (written through its own atomic PNG writer)."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "still.png"
        image.save(str(path))
        return path.read_bytes()


class Video:
    """An MP4 file; Jupyter shows it inline (embedded, so the notebook carries it)."""

    def __init__(self, path):
        self.path = Path(path)

    def __fspath__(self):
        return os.fspath(self.path)

    def __repr__(self):
        return f"Video({str(self.path)!r})"

    def _repr_html_(self):
        data = base64.b64encode(self.path.read_bytes()).decode("ascii")
        return ('<video controls loop muted playsinline style="max-width:100%">'
                f'<source src="data:video/mp4;base64,{data}" type="video/mp4"></video>')
