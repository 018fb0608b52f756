"""crater.run() and crater.open_run(): run folders (docs/run-folder.md) as Python objects.

A Run reads what a run wrote: summary.json as a dict, trajectory.csv and energy.csv as numpy
structured arrays (pandas DataFrames through .dataframe() where pandas is installed), the
stored states by time as dicts of numpy arrays (read by the C++ code that wrote them), and
frames drawn on demand by the off-screen renderer, shown inline in Jupyter.
"""

import io
import json
import os
import sys
import threading

import numpy as np

from . import _crater


class RunFolderError(ValueError):
    """A run folder that is missing, incomplete or damaged: the message names the file."""


def _read_table(path):
    """A CSV table with a header row as a numpy structured array (one field a column)."""
    try:
        with open(path, encoding="utf-8") as f:
            header = f.readline().strip()
            body = f.read()
    except OSError as e:
        raise RunFolderError(f"{path}: cannot be read ({e.strerror})") from None
    names = header.split(",")
    if not header or any(not n for n in names):
        raise RunFolderError(f"{path}: no header row of column names")
    dtype = [(n, "f8") for n in names]
    if not body.strip():
        return np.zeros(0, dtype=dtype)
    try:
        values = np.loadtxt(io.StringIO(body), delimiter=",", ndmin=2)
    except ValueError as e:
        raise RunFolderError(f"{path}: a row is not {len(names)} numbers ({e})") from None
    if values.shape[1] != len(names):
        raise RunFolderError(f"{path}: rows have {values.shape[1]} columns, the header {len(names)}")
    table = np.zeros(values.shape[0], dtype=dtype)
    for k, n in enumerate(names):
        table[n] = values[:, k]
    return table


class Run:
    """A run folder, read on demand. Use crater.open_run(path) or the result of crater.run()."""

    def __init__(self, path):
        self.path = os.fspath(path)
        if not os.path.isdir(self.path):
            raise RunFolderError(f"{self.path}: not a run folder (no such directory)")
        summary_path = os.path.join(self.path, "summary.json")
        try:
            with open(summary_path, encoding="utf-8") as f:
                self.summary = json.load(f)
        except FileNotFoundError:
            raise RunFolderError(f"{summary_path}: missing (the run has not written its summary; "
                                 "a run still going or killed writes it at its end)") from None
        except (OSError, ValueError) as e:
            raise RunFolderError(f"{summary_path}: not a readable JSON summary ({e})") from None
        if not isinstance(self.summary, dict) or "status" not in self.summary:
            raise RunFolderError(f"{summary_path}: not a run summary (no status)")
        self._tables = {}
        self._state_paths = None
        self._state_times = None
        self._renderer = None

    # -- what the run wrote ---------------------------------------------------------------
    @property
    def status(self):
        """"done", "failed" or "interrupted"."""
        return self.summary["status"]

    @property
    def scene(self):
        """The scene as run (scene.yaml) as a crater.Scene."""
        return _crater.Scene.load(os.path.join(self.path, "scene.yaml"))

    def _table(self, name):
        if name not in self._tables:
            self._tables[name] = _read_table(os.path.join(self.path, name + ".csv"))
        return self._tables[name]

    @property
    def trajectory(self):
        """trajectory.csv: t, x, y, vx, vy, omega, fx, fy, torque of the projectile."""
        return self._table("trajectory")

    @property
    def energy(self):
        """energy.csv: t and the energy terms [J], residual and relative_residual."""
        return self._table("energy")

    @property
    def final_state(self):
        """final_state.csv (kind as a string column), a numpy structured array."""
        path = os.path.join(self.path, "final_state.csv")
        try:
            return np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
        except OSError as e:
            raise RunFolderError(f"{path}: cannot be read ({e})") from None

    def dataframe(self, name):
        """A table ("trajectory", "energy") as a pandas DataFrame (needs pandas)."""
        try:
            import pandas
        except ImportError:
            raise ImportError("Run.dataframe needs pandas (Debian: python3-pandas); "
                              "Run.trajectory and Run.energy are numpy arrays without it") from None
        return pandas.DataFrame(self._table(name))

    # -- stored states --------------------------------------------------------------------
    @property
    def state_paths(self):
        if self._state_paths is None:
            self._state_paths = _crater._state_paths(self.path)
        return self._state_paths

    @property
    def state_times(self):
        """The simulated time of each stored state [s], in order."""
        if self._state_times is None:
            # A state is stored with each energy row (RunOutputs::record); read the files'
            # own times where the counts differ.
            energy_path = os.path.join(self.path, "energy.csv")
            times = self.energy["t"] if os.path.exists(energy_path) else np.zeros(0)
            if len(times) == len(self.state_paths):
                self._state_times = np.array(times)
            else:
                self._state_times = np.array([self._read(p)["time"] for p in self.state_paths])
        return self._state_times

    def _read(self, path):
        try:
            return _crater._read_state(path)
        except _crater.InputError as e:
            raise RunFolderError(str(e)) from None

    def _nearest(self, t):
        if not self.state_paths:
            raise RunFolderError(f"{self.path}: no stored states (states/ is empty; output.states: false?)")
        return int(np.argmin(np.abs(self.state_times - t)))

    def state(self, t):
        """The stored state nearest time t [s]: a dict of numpy arrays in id order (x, y, vx,
        vy, omega, angle, radius, contact_force, kind, id), its time, the box and contacts."""
        return self._read(self.state_paths[self._nearest(t)])

    # -- frames ---------------------------------------------------------------------------
    def frame(self, t, colour=None, width=640, height=480):
        """The stored state nearest t [s] drawn as the run's frames are (scene.yaml's
        output.frames look, the run's camera), as an RGBA uint8 array (height, width, 4).
        colour: force | speed | size | photoelastic | order; None: the scene's. The array is
        a crater.Frame, which Jupyter shows inline."""
        if not _crater.has_renderer:
            raise RuntimeError("this crater module was built without the renderer")
        if self._renderer is None:
            try:
                self._renderer = _crater._FrameRenderer(self.path)
            except _crater.InputError as e:
                raise RunFolderError(str(e)) from None
        path = self.state_paths[self._nearest(t)]
        return self._renderer.render(path, colour or "", int(width), int(height)).view(Frame)

    def _repr_png_(self):
        """Jupyter: the last stored state, drawn."""
        if not _crater.has_renderer or not self.state_paths:
            return None
        return png_bytes(self.frame(self.state_times[-1]))

    def __repr__(self):
        return (f"<crater.Run {self.path}: {self.status}, {self.summary.get('steps')} steps, "
                f"t = {self.summary.get('sim_time')} s>")


class Frame(np.ndarray):
    """An RGBA uint8 picture (height, width, 4), top row first: a numpy array that Jupyter
    shows as an image."""

    def _repr_png_(self):
        return png_bytes(np.asarray(self))


def png_bytes(image):
    """An RGBA uint8 image (height, width, 4) as PNG file bytes (zlib, no other package)."""
    import struct
    import zlib

    image = np.ascontiguousarray(image, dtype=np.uint8)
    height, width = image.shape[:2]
    raw = b"".join(b"\x00" + image[row].tobytes() for row in range(height))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 6)) +
            chunk(b"IEND", b""))


def open_run(path):
    """The run folder at `path` as a Run (RunFolderError if it is missing or damaged)."""
    return Run(path)


def run(scene, out=None, threads=1, quiet=None, resume=False, bed_cache=None):
    """Runs `scene` (a crater.Scene or a scene file's path) into the folder `out` (default
    runs/<name>) through the engine's run loop, as `crater run` does, and returns its Run.
    With scene None and resume=True, continues the run in `out` with its own scene.yaml.

    quiet: None shows progress on stderr when it is a terminal (not in a notebook).
    resume=True continues the run in `out` from its checkpoint (as crater run --resume).
    Ctrl-C (on the main thread) finishes the step, writes the checkpoint, closes the
    outputs and raises KeyboardInterrupt; a blow-up raises crater.NumericalFailure and a
    failed write OSError, the outputs so far kept in `out` either way.
    """
    if scene is None:
        if not resume or out is None:
            raise ValueError("crater.run: give a scene, or out=RUN_DIR with resume=True")
        out = os.fspath(out)
        scene = _crater.Scene.load(os.path.join(out, "scene.yaml"))
        done = os.path.join(out, "summary.json")
        if not os.path.exists(os.path.join(out, "checkpoint.bin")) and os.path.exists(done):
            finished = Run(out)
            if finished.status == "done":
                return finished  # as crater run --resume: already done, nothing to resume
    if not isinstance(scene, _crater.Scene):
        scene = _crater.Scene.load(os.fspath(scene))
    out = os.fspath(out) if out is not None else os.path.join("runs", scene.name)
    if quiet is None:
        quiet = not (hasattr(sys.stderr, "isatty") and sys.stderr.isatty())
    on_main = threading.current_thread() is threading.main_thread()
    result = _crater._run(scene, out, threads=int(threads), quiet=bool(quiet), resume=bool(resume),
                          handle_signals=on_main, bed_cache=os.fspath(bed_cache or ""))
    code = result["exit_code"]
    if code == 130:
        raise KeyboardInterrupt(f"interrupted; outputs so far are in {out}; "
                                f"crater.run(..., out={out!r}, resume=True) continues it")
    if code == 3:
        raise _crater.NumericalFailure(result["message"] + f" (outputs so far in {out})")
    if code != 0:
        raise OSError(result["message"])
    return Run(out)
