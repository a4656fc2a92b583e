"""Timing helper shared by the benchmark scripts (run them as scripts: this
folder is then on sys.path)."""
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
