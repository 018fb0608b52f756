"""crater.World(scene) preparing a bed the cache does not hold: the CLI's progress line on a
terminal, none where Python's stderr is not one (a notebook), and Ctrl-C during the
preparation raising KeyboardInterrupt with only the settling's checkpoint in the cache.

Each case is a child Python whose stderr is a pseudo-terminal (the progress line prints
after 2 s there, every second), on a bed of 4,000 grains that takes some 20 s to
prepare, interrupted by SIGINT from this process."""
import os
import pty
import re
import select
import signal
import subprocess
import sys
import time

BIG_BED = """
name: big-bed
domain: {width: 0.16, height: 0.2}
bed: {count: 4000, seed: 5}
time: {end: 1.0e-3}
"""

CHILD = (
    "import io, os, sys, crater\n"
    "cache = sys.argv[1]\n"
    "if sys.argv[2] == 'notebook':\n"
    "    sys.stderr = io.StringIO()  # as in Jupyter: Python's stderr is no terminal, fd 2 may be\n"
    f"scene = crater.Scene.from_yaml({BIG_BED!r})\n"
    "print('preparing', flush=True)\n"
    "try:\n"
    "    crater.World(scene, bed_cache=cache)\n"
    "    print('built', flush=True)\n"
    "except KeyboardInterrupt as e:\n"
    "    files = sorted(os.listdir(cache)) if os.path.isdir(cache) else []\n"
    "    print('interrupted:', e, '| cache:', files, flush=True)\n"
)


class Child:
    """The child Python, its stderr on a pseudo-terminal whose output this reads."""

    def __init__(self, crater_module, cache, mode):
        env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(crater_module.__file__)))
        master, slave = pty.openpty()
        self.process = subprocess.Popen([sys.executable, "-c", CHILD, str(cache), mode],
                                        stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                        stderr=slave, env=env, text=True)
        os.close(slave)
        self.master = master
        self.terminal = b""
        assert self.process.stdout.readline().strip() == "preparing"

    def read_terminal(self, seconds, until=None):
        """What the terminal shows within `seconds`, or until it shows `until`."""
        end = time.monotonic() + seconds
        while time.monotonic() < end and not (until and until in self.terminal):
            ready, _, _ = select.select([self.master], [], [], 0.05)
            if ready:
                try:
                    self.terminal += os.read(self.master, 4096)
                except OSError:  # the child has closed it
                    break
        return self.terminal

    def interrupt(self):
        """SIGINT; the child's stdout after it, and the seconds it took to end."""
        start = time.monotonic()
        self.process.send_signal(signal.SIGINT)
        out, _ = self.process.communicate(timeout=60)
        took = time.monotonic() - start
        self.read_terminal(0.2)
        os.close(self.master)
        return out.strip(), took


def test_preparation_shows_progress_on_a_terminal_and_ctrl_c_stops_it(crater_module, tmp_path):
    cache = tmp_path / "beds"
    child = Child(crater_module, cache, "terminal")
    start = time.monotonic()
    shown = child.read_terminal(60, until=b"preparing bed: settling, t = ")
    assert b"preparing bed: settling, t = " in shown, shown
    first_line = time.monotonic() - start
    out, took = child.interrupt()
    assert out.startswith("interrupted: interrupted while preparing the bed; its settling so far is kept"), out
    # No bed, whole or partial: only the settling's checkpoint, which the next preparation continues.
    assert re.search(r"\| cache: \['bed-[0-9a-f]{16}\.settling'\]$", out), out
    assert took < 5.0  # the preparation looks at the signals every 100 steps, 50 ms at most
    assert child.process.returncode == 0

    # Where Python's stderr is no terminal (Jupyter), quiet: nothing in 1.5 times the time
    # the terminal took to show its first line.
    quiet = Child(crater_module, cache, "notebook")
    quiet.read_terminal(1.5 * first_line + 0.5)
    out, _ = quiet.interrupt()
    assert out.startswith("interrupted:"), out
    assert b"preparing bed" not in quiet.terminal, quiet.terminal
