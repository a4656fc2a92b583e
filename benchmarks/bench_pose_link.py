"""Cost of the pose link in the control tick (urs6_pin/pose_link.py), real UDP sockets on 127.0.0.1.

    python benchmarks/bench_pose_link.py [--quick] [--n 20000] [--passes 3]

Per pass, median per call of: ``PoseReceiver.poll`` on an empty socket (what
most ticks cost) against its floor, a bare non-blocking ``recv_into`` raising
BlockingIOError; ``poll`` reading one waiting packet (sent, then waited for
with select() outside the timed part) against the floor of its checks, one
``hmac.digest`` of 84 bytes; ``encode_packet`` and ``decode_packet``.
"""
from __future__ import annotations

import hmac
import os
import platform
import select
import socket
import statistics
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from urs6_pin.vision import pose_link as pl  # noqa: E402

from timing import calls_and_passes  # noqa: E402
from timing import calls_us as timed


def main():
    n, passes = calls_and_passes(__doc__)
    key = pl.generate_key()
    pose = pin.SE3(pin.exp3(np.array([0.1, -0.2, 0.3])), np.array([0.01, 0.02, 0.55]))
    data = pl.encode_packet(key, 1, 0.0, pose)
    body = data[:pl.BODY_SIZE]
    print(f"# urs6 pose-link benchmark ({platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}); {n} calls x {passes} passes; load average "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    rows = {k: [] for k in ("bare recv_into (empty)", "poll, empty socket", "hmac.digest, 84 bytes",
                            "poll, one packet", "encode_packet", "decode_packet")}
    with pl.PoseReceiver(key, max_age=1e9, max_future=1e9) as rx, pl.PoseSender(rx.address, key) as tx:
        bare = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        bare.bind(("127.0.0.1", 0))
        bare.setblocking(False)
        buf = bytearray(2048)

        def bare_recv():
            try:
                bare.recv_into(buf)
            except BlockingIOError:
                pass

        def one_waiting():
            tx.send(pose)
            select.select([rx.socket], [], [], 1.0)

        try:
            for _ in range(passes):
                rows["bare recv_into (empty)"].append(timed(bare_recv, n))
                rows["poll, empty socket"].append(timed(rx.poll, n))
                rows["hmac.digest, 84 bytes"].append(timed(lambda: hmac.digest(key, body, "sha256"), n))
                rows["poll, one packet"].append(timed(rx.poll, n, prepare=one_waiting))
                rows["encode_packet"].append(timed(lambda: pl.encode_packet(key, 1, 0.0, pose), n))
                rows["decode_packet"].append(timed(lambda: pl.decode_packet(key, data), n))
        finally:
            bare.close()
        assert rx.counters.accepted == passes * n, rx.counters
    for name, ts in rows.items():
        print(f"  {name:26s} {statistics.median(ts):6.2f} us  (passes: {', '.join(f'{t:.2f}' for t in ts)})")
    r1 = statistics.median(a / b for a, b in zip(rows["poll, empty socket"], rows["bare recv_into (empty)"],
                                                 strict=True))
    r2 = statistics.median(a / b for a, b in zip(rows["poll, one packet"], rows["hmac.digest, 84 bytes"],
                                                 strict=True))
    print(f"  ratios: empty poll / bare recv_into {r1:.1f}x; one-packet poll / hmac.digest {r2:.1f}x")


if __name__ == "__main__":
    main()
