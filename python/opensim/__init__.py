"""OpenSIM from Python: the thesis's particle systems, simulated and rendered off-screen.

    import opensim
    s = opensim.Scene("rope", ks=200)      # a builtin demo with parameters
    s.step(30)                             # one second at 30 frames a second
    s.positions                            # (n, 3) NumPy view on the simulation, no copy
    s.render("rope.mp4", seconds=5)        # shows inline in Jupyter

Build your own: opensim.Simulation, ParticleSystem, SpringList, the forces, then
opensim.Scene(simulation) to render it.
"""
import os as _os
from pathlib import Path as _Path


def _locate_data():
    # The program looks for its data folders upwards from its executable; for the module the
    # executable is python3, so the same search starts from this package instead: installed,
    # <prefix>/share/opensim/<name>; in a build tree, the source tree beside it or named in
    # opensim-source-dir.txt. The environment, when set, wins (as in the program).
    here = _Path(__file__).resolve().parent
    for variable, name, probe in (("OPENSIM_ASSETS", "assets", "meshes"),
                                  ("OPENSIM_SHADERS", "shaders", "mesh.vert"),
                                  ("OPENSIM_SCENES_BUILTIN", "scenes", "rope.toml"),
                                  ("OPENSIM_DOCS", "docs", "demos")):
        if _os.environ.get(variable):
            continue
        for folder in here.parents:
            candidates = [folder / "share" / "opensim" / name, folder / name]
            marker = folder / "opensim-source-dir.txt"
            if marker.is_file():
                candidates.append(_Path(marker.read_text().splitlines()[0]) / name)
            found = next((c for c in candidates if (c / probe).exists()), None)
            if found:
                _os.environ[variable] = str(found)
                break


_locate_data()

from ._opensim import (  # noqa: E402
    BehaviourForce, BehaviourFunction, CompareError, CompareResult, ConstantAcceleration,
    DistanceConstraint, Force, Image, ImageError, PairwiseCoulomb, PairwiseGravitation,
    ParamError, ParticleSystem, RenderError, Simulation, SimulationError, Spring, SpringForce,
    SpringList, Viscosity, Weight, ZeroLengthSpring, compare, demo_info, demos, diff_image,
    integrator_order, integrators, load_image)
from ._opensim import Scene as _Scene  # noqa: E402
from .display import Video, image_png  # noqa: E402

Image._repr_png_ = image_png


class Scene(_Scene):
    __doc__ = _Scene.__doc__

    def render(self, path, seconds=None, *, width=1280, height=720, samples=4, show=None):
        """Writes an MP4 of `seconds` (default: the demo's length) from the current frame
        and returns a Video, which Jupyter shows inline. Ctrl-C stops it between frames,
        keeping a playable video of the frames done."""
        self._render(_os.fspath(path), seconds=seconds, width=width, height=height,
                     samples=samples, show=show)
        return Video(path)

    def _repr_png_(self):
        return image_png(self.still(width=640, height=360))

    def __repr__(self):
        return f"<opensim.Scene {self.name!r} frame {self.frame} t={self.time:.3f} s>"


__all__ = [name for name in dir() if not name.startswith("_")]
