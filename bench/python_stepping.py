#!/usr/bin/env python3
"""Stepping from Python against the CLI on the performance reference problem
(scenes/bench/reference.yaml: 16,000 grains, a 12 mm disk at 35 m/s).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_stepping.py [--rounds R] [--steps S]
        [--threads T] [--chunk C] [--crater build/crater] [--cpu N]
        [--scene SCENE.yaml] [--set KEY=VALUE]...

Each round runs, in an order that alternates from round to round, `crater run` twice (A and
A': the A/A pair, whose ratio shows the machine's noise floor) and a crater.World stepped
from Python in chunks of C steps (default 100), S steps each (default 2000), on T threads.
The Python side does what the CLI's loop does besides stepping: it takes the energy terms
at every output.interval, as the CLI's energy.csv row. Each figure is the rate of steps
S+1 to 2S, so that what a run does once drops out: for the CLI the difference of
summary.json's run_wall_time_s between a run of 2S steps and one of S (the first row and
the checkpoint written as its loop starts cancel), for Python the lap from step S to 2S.
Prints each round's three rates, then the medians of Python/A and of A'/A over the rounds,
with quartiles. The bed is prepared on first use and cached (minutes on a 2-core machine).
Run it on an idle machine; the issue's bound is Python/A at most 1.02.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SCENE = os.path.join(ROOT, "scenes", "bench", "reference.yaml")


def cli_seconds(crater, scene, sets, steps, dt, threads, out):
    """summary.json's run_wall_time_s of `crater run` for `steps` steps: its loop [s]."""
    cmd = [crater, "run", scene, "--out", out, "--quiet", "--threads", str(threads),
           *[f"--set={s}" for s in sets], f"--set=time.end={steps * dt!r}"]
    subprocess.run(cmd, check=True)
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    return summary["run_wall_time_s"], summary["n_particles"]


def cli_rate(crater, scene, sets, steps, dt, threads, out):
    """Particle-steps/s of the CLI's steps S+1..2S: the loop time of a run of 2S steps less
    that of a run of S, so that what a run does once (the first row, the checkpoint written
    as the loop starts) drops out."""
    t1, n = cli_seconds(crater, scene, sets, steps, dt, threads, out + "-1")
    t2, _ = cli_seconds(crater, scene, sets, 2 * steps, dt, threads, out + "-2")
    return steps * n / (t2 - t1)


def python_rate(scene, steps, dt, threads, chunk):
    """Particle-steps/s of a World's steps S+1..2S, stepped in chunks, the energy taken at
    every output interval as the CLI's rows take it."""
    import crater

    scene = scene.copy().set("time.end", 2 * steps * dt)
    world = crater.World(scene, threads=threads)
    output_interval = scene.output_interval
    next_output = 1
    done = 0
    laps = []
    start = time.perf_counter()
    for target in (steps, 2 * steps):
        while done < target:
            n = min(chunk, target - done)
            world.step(n)
            done += n
            if world.time >= next_output * output_interval - 0.5 * world.dt:
                world.energy()
                next_output += 1
        laps.append(time.perf_counter() - start)
    return steps * len(world) / (laps[1] - laps[0])


def quartiles(values):
    q = statistics.quantiles(values, n=4) if len(values) > 1 else [values[0]] * 3
    return f"median {q[1]:.4f} (quartiles {q[0]:.4f} .. {q[2]:.4f})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=10)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--chunk", type=int, default=100)
    parser.add_argument("--crater", default=os.path.join(ROOT, "build", "crater"))
    parser.add_argument("--cpu", type=int, default=None, help="pin every case to this CPU")
    parser.add_argument("--scene", default=SCENE, help="another scene (default the reference)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a scene value for both sides, as crater run --set")
    args = parser.parse_args()
    import crater

    if args.cpu is not None:
        os.sched_setaffinity(0, {args.cpu})  # this process (Python's case) and its children
    scene = crater.Scene.load(args.scene)
    for item in args.set:
        key, _, value = item.partition("=")
        scene.set(key, value)
    dt = scene.check()["dt"]
    py_over_a, aa = [], []
    with tempfile.TemporaryDirectory() as work:
        # A first, unmeasured run prepares (or finds) the bed for both sides.
        cli_seconds(args.crater, args.scene, args.set, 10, dt, args.threads, os.path.join(work, "warm"))
        for r in range(args.rounds):
            rates = {}
            order = ["A", "py", "A'"] if r % 2 == 0 else ["A'", "py", "A"]
            for case in order:
                if case == "py":
                    rates[case] = python_rate(scene, args.steps, dt, args.threads, args.chunk)
                else:
                    rates[case] = cli_rate(args.crater, args.scene, args.set, args.steps, dt,
                                           args.threads, os.path.join(work, f"r{r}{case}"))
            # Cost ratios: time per particle-step, Python over A, and A' over A.
            py_over_a.append(rates["A"] / rates["py"])
            aa.append(rates["A"] / rates["A'"])
            a2 = rates["A'"]
            print(f"round {r + 1}: A {rates['A']:.4g}, A' {a2:.4g}, "
                  f"Python {rates['py']:.4g} particle-steps/s; cost Python/A {py_over_a[-1]:.4f}, "
                  f"A'/A {aa[-1]:.4f}", flush=True)
    print(f"cost of stepping from Python (chunks of {args.chunk}) over the CLI: {quartiles(py_over_a)}")
    print(f"A/A (the CLI against itself, the noise floor):          {quartiles(aa)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
