#!/usr/bin/env python3
"""Stepping from Python against the CLI on the performance reference problem
(scenes/bench/reference.yaml: 16,000 grains, a 12 mm disk at 35 m/s).

    PYTHONPATH=build/python python3 bench/python_stepping.py [--rounds R] [--steps S]
        [--threads T] [--chunk C] [--crater build/crater] [--cpu N]

Each round runs, in an order that alternates from round to round, `crater run` twice (A and
A': the A/A pair, whose ratio shows the machine's noise floor) and a crater.World stepped
from Python in chunks of C steps (default 100), S steps each (default 2000), on T threads.
The Python side does what the CLI's loop does besides stepping: it takes the energy terms
at every output.interval, as the CLI's energy.csv row; the CLI's figure is summary.json's
particle_steps_per_s (its stepping loop, rows included), Python's the same over its loop.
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
DT = 7.4e-8  # the scene's time.dt [s]


def cli_rate(crater, steps, threads, out, pin):
    end = f"{steps * DT!r}"
    cmd = pin + [crater, "run", SCENE, "--out", out, "--quiet", "--threads", str(threads),
                 f"--set=time.end={end}"]
    subprocess.run(cmd, check=True)
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        return json.load(f)["particle_steps_per_s"]


def python_rate(crater_module, steps, threads, chunk):
    scene = crater_module.Scene.load(SCENE).set("time.end", steps * DT)
    world = crater_module.World(scene, threads=threads)
    output_interval = 1.0e-4  # the scene's output.interval [s]
    next_output = 1
    done = 0
    start = time.perf_counter()
    while done < steps:
        n = min(chunk, steps - done)
        world.step(n)
        done += n
        if world.time >= next_output * output_interval - 0.5 * world.dt:
            world.energy()
            next_output += 1
    world.energy()
    elapsed = time.perf_counter() - start
    return steps * len(world) / elapsed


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
    args = parser.parse_args()
    import crater as crater_module

    pin = []
    if args.cpu is not None:
        os.sched_setaffinity(0, {args.cpu})  # this process (Python's case) and its children
    py_over_a, aa = [], []
    with tempfile.TemporaryDirectory() as work:
        # A first, unmeasured run prepares (or finds) the bed for both sides.
        cli_rate(args.crater, 10, args.threads, os.path.join(work, "warm"), pin)
        for r in range(args.rounds):
            rates = {}
            order = ["A", "py", "A'"] if r % 2 == 0 else ["A'", "py", "A"]
            for case in order:
                if case == "py":
                    rates[case] = python_rate(crater_module, args.steps, args.threads, args.chunk)
                else:
                    rates[case] = cli_rate(args.crater, args.steps, args.threads,
                                           os.path.join(work, f"r{r}{case}"), pin)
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
