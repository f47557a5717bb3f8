"""Student's t 95 % intervals for the experiment scripts (conventions: statistics.md), one copy of the t-table.

  from ci95 import ci, t975   # with scenarios/paper on sys.path
"""
import math
import statistics

# t(0.975, dof) for dof 1..30; beyond 30 the dof-30 value (slightly conservative).
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
        2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def t975(dof):
    """t(0.975, dof) for dof >= 1."""
    return T975[min(dof, len(T975)) - 1]


def ci(xs):
    """(mean, half-width of the 95 % t-interval, n); the half-width is nan for n < 2."""
    n = len(xs)
    m = statistics.fmean(xs)
    if n < 2:
        return m, float("nan"), n
    return m, t975(n - 1) * statistics.stdev(xs) / math.sqrt(n), n
