"""Crater from Python: scenes, runs, run folders and a world stepped by hand.

    import crater
    scene = crater.Scene.load("scenes/two_disks.yaml").set("time.end", 1e-3)
    print(scene.check()["dt"])
    run = crater.run(scene, out="runs/two-disks")       # as `crater run` does
    print(run.summary["state_hash"], run.energy["kinetic"][-1])
    w = crater.World(scene)                              # or step it yourself
    w.step(100); print(w.time, w.x[:3], w.ids[:3])

The API is described in docs/python.md. Errors: bad input is crater.InputError (a
ValueError) with the message the command line gives; a blow-up crater.NumericalFailure (a
RuntimeError); a damaged run folder crater.RunFolderError (a ValueError).
"""

from ._crater import InputError, NumericalFailure, Scene, World, __version__, has_renderer
from ._runs import Frame, Run, RunFolderError, open_run, png_bytes, run

__all__ = [
    "Frame",
    "InputError",
    "NumericalFailure",
    "Run",
    "RunFolderError",
    "Scene",
    "World",
    "__version__",
    "has_renderer",
    "open_run",
    "png_bytes",
    "run",
]
