"""Timing helper shared by the benchmark scripts (run them as scripts: this
folder is then on sys.path)."""
import argparse
import statistics
import time


def median_us(fn, args_list):
    """Median wall time (us) of fn(*args) over the argument tuples."""
    ts = []
    for a in args_list:
        t0 = time.perf_counter_ns()
        fn(*a)
        ts.append(time.perf_counter_ns() - t0)
    return statistics.median(ts) / 1e3


def calls_us(fn, n, prepare=None):
    """Median wall time (us) of n calls ``fn()``; ``prepare()``, when given, runs
    untimed before each call (e.g. put a packet in the socket, reset a state)."""
    ts = []
    clock = time.perf_counter_ns
    for _ in range(n):
        if prepare is not None:
            prepare()
        t0 = clock()
        fn()
        ts.append(clock() - t0)
    return statistics.median(ts) / 1e3


def per_value_us(fn, values):
    """Median wall time (us) of ``fn(v)`` over ``values`` (one argument, no tuple to unpack)."""
    ts = []
    clock = time.perf_counter_ns
    for v in values:
        t0 = clock()
        fn(v)
        ts.append(clock() - t0)
    return statistics.median(ts) / 1e3


def calls_and_passes(description: str | None = None) -> tuple[int, int]:
    """``(calls per pass, passes)`` from the command line: ``--n`` (default
    20000) and ``--passes`` (default 3), or ``--quick`` for 2000 calls in one pass."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--quick", action="store_true", help="2000 calls, 1 pass (a few seconds)")
    ap.add_argument("--n", type=int, default=20000, help="calls per pass (default 20000)")
    ap.add_argument("--passes", type=int, default=3, help="timed passes (default 3)")
    args = ap.parse_args()
    return (2000, 1) if args.quick else (args.n, args.passes)
