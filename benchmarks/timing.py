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
