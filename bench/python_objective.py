#!/usr/bin/python3
"""What a Python objective costs per candidate (docs/performance.md).

Packs the 100 BR7 streams with firstfit, then with a trivial Python
objective and with the contact-perimeter objective of
examples/python_objective.py, and prints the time per stream and per call
(median of five rounds; time.perf_counter around graspack.pack, one thread):

    PYTHONPATH=build/release/python taskset -c 1 /usr/bin/python3 bench/python_objective.py
"""
import os
import statistics
import sys
import time

import graspack

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "examples"))
from python_objective import contact  # noqa: E402

STREAMS = [graspack.items(graspack.generate("BR7", problem=p)) for p in range(1, 101)]


def per_stream(objective=None, **kw):
    calls = [0]

    def counted(c):
        calls[0] += 1
        return objective(c)

    t0 = time.perf_counter()
    for s in STREAMS:
        graspack.pack(s, objective=counted, **kw) if objective else graspack.pack(s, algorithm="firstfit", **kw)
    return (time.perf_counter() - t0) / len(STREAMS), calls[0] / len(STREAMS)


def main():
    rows = []
    for _ in range(5):
        base, _ = per_stream()
        trivial, n = per_stream(lambda c: 0)
        gripper, m = per_stream(contact, margins="gripper")
        rows.append((base, trivial, n, (trivial - base) / n, gripper, m, gripper / m))
    med = [statistics.median(r[i] for r in rows) for i in range(7)]
    print(f"firstfit {1e3 * med[0]:.3f} ms per stream")
    print(f"trivial objective {1e3 * med[1]:.3f} ms per stream, {med[2]:.0f} calls, {1e6 * med[3]:.2f} us per call")
    print(f"contact objective, gripper margins {1e3 * med[4]:.2f} ms per stream, {med[5]:.0f} calls, "
          f"{1e6 * med[6]:.1f} us per call")


if __name__ == "__main__":
    main()
