"""The UDP pose link (urs6_pin/pose_link.py) with real sockets on 127.0.0.1.

Time is an injected clock: no test sleeps or asserts on wall-clock timing.  The only wait is for a
datagram to arrive (select() on the receiver's socket, bounded), after which every assertion is on
counters and contents.  Every socket a test opens is closed by its fixture.
"""
import hashlib
import hmac
import itertools
import math
import re
import select
import socket
import struct
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from urs6_pin.exceptions import InvalidInput, Urs6Error
from urs6_pin.vision import pose_link as pl

KEY = bytes(range(32))
T0 = 1_000_000.0                      # s on the fake clock; multiples of 1/1024 are exact in f64
DOCS = Path(__file__).resolve().parents[1] / "docs" / "pose_link.md"


class FakeClock:
    def __init__(self, t=T0):
        self.t = t

    def __call__(self):
        return self.t


@pytest.fixture
def clock():
    return FakeClock()


@pytest.fixture
def rx(clock):
    with pl.PoseReceiver(KEY, max_age=0.25, max_future=0.01, clock=clock) as r:
        yield r
    assert r.socket.fileno() == -1


@pytest.fixture
def tx(rx, clock):
    with pl.PoseSender(rx.address, KEY, clock=clock) as s:
        yield s
    assert s.socket.fileno() == -1


@pytest.fixture
def raw(rx):
    """A plain UDP socket on 127.0.0.1 to inject crafted datagrams into the receiver."""
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    yield lambda data: s.sendto(data, rx.address)
    s.close()


def deliver(rx, count, now=None):
    """Poll until ``count`` more datagrams have been read (waiting for arrival with select, bounded);
    return the samples poll returned."""
    target = rx.counters.received + count
    got = []
    for _ in range(100):
        if rx.counters.received >= target:
            break
        select.select([rx.socket], [], [], 0.1)
        s = rx.poll(now)
        if s is not None:
            got.append(s)
    assert rx.counters.received == target, rx.counters
    assert rx.poll(now) is None                       # nothing more was waiting
    return got


def pose_of(rng):
    return pin.SE3(pin.exp3(rng.normal(0, 1.5, 3)), rng.normal(0, 0.3, 3))


def packet(seq, t=T0, pose=None, key=KEY, **kw):
    return pl.encode_packet(key, seq, t, pose if pose is not None else pin.SE3.Identity(), **kw)


def resign(body: bytes, key=KEY) -> bytes:
    return body + hmac.new(key, body, hashlib.sha256).digest()


def accepted_one(rx, raw, seq, t=T0):
    raw(packet(seq, t))
    deliver(rx, 1)
    assert rx.latest.sequence == seq
    return rx.latest


# --------------------------------------------------------------------------- format

def test_encode_decode_round_trip(rng):
    for k in range(200):
        pose = pose_of(rng)
        t = T0 + rng.uniform(-1e3, 1e3)
        seq = int(rng.integers(0, 2 ** 63)) * 2 + k % 2
        q = float(rng.uniform(0, 3))
        s = pl.decode_packet(KEY, packet(seq, t, pose, marker_id=k, quality=q))
        assert (s.sequence, s.capture_time, s.marker_id, s.visible) == (seq, t, k, True)
        assert s.quality == float(np.float32(q))
        assert np.abs(s.pose.homogeneous - pose.homogeneous).max() <= 1e-12
    s = pl.decode_packet(KEY, pl.encode_packet(KEY, 2 ** 64 - 1, T0, None, visible=False, marker_id=65535))
    assert s.pose is None and not s.visible and math.isnan(s.quality) and s.sequence == 2 ** 64 - 1


def test_packet_layout_is_the_documented_one(rng):
    pose = pose_of(rng)
    data = packet(123456789012, 1234.5, pose, marker_id=42, quality=0.75)
    assert len(data) == pl.PACKET_SIZE == 116
    # read it back at the documented offsets, independently of the module's struct
    assert data[0:2] == b"U6" and data[2] == 1 and data[3] == 1
    assert struct.unpack_from("<H", data, 4) == (42,) and struct.unpack_from("<H", data, 6) == (0,)
    assert struct.unpack_from("<Q", data, 8) == (123456789012,)
    assert struct.unpack_from("<d", data, 16) == (1234.5,)
    assert np.array_equal(struct.unpack_from("<3d", data, 24), pose.translation)
    xyzw = np.array(struct.unpack_from("<4d", data, 48))
    assert abs(np.linalg.norm(xyzw) - 1) < 1e-15 and xyzw[3] >= 0
    assert np.allclose(pin.Quaternion(xyzw[3], *xyzw[:3]).toRotationMatrix(), pose.rotation, atol=1e-15)
    assert struct.unpack_from("<f", data, 80) == (0.75,)
    assert data[84:] == hmac.new(KEY, data[:84], hashlib.sha256).digest()


def _doc_rows(lines, split):
    rows = []
    for line in lines:
        cells = [c.strip() for c in split(line)]
        if len(cells) >= 4 and cells[0].isdigit() and cells[1].isdigit():
            rows.append((cells[3], int(cells[0]), int(cells[1])))
    return rows


def test_docs_and_docstring_tables_match_the_code():
    sizes = {name: struct.calcsize("<" + code) for name, _, code in pl.FIELDS}
    want = [(name, off, sizes[name]) for name, off, _ in pl.FIELDS]
    assert all(a[1] + a[2] == b[1] for a, b in itertools.pairwise(want)) and want[-1][1] + 32 == 116
    md = DOCS.read_text()
    assert _doc_rows(md.splitlines(), lambda s: s.strip().strip("|").split("|")) == want
    assert _doc_rows(pl.__doc__.splitlines(), lambda s: re.split(r"\s{2,}", s.strip())) == want


def test_the_docs_standalone_encoder_speaks_the_format(rng):
    code = re.search(r"```python\n(import hashlib.*?)```", DOCS.read_text(), re.DOTALL).group(1)
    ns = {}
    exec(code, ns)                                      # noqa: S102 (our own documentation)
    pose = pose_of(rng)
    xyzw = pin.Quaternion(pose.rotation).coeffs()
    xyzw = -xyzw if xyzw[3] < 0 else xyzw
    theirs = ns["pack_pose_packet"](KEY, 77, 12.25, pose.translation, xyzw, marker_id=3, quality=1.5)
    assert theirs == packet(77, 12.25, pose, marker_id=3, quality=1.5)
    lost = ns["pack_pose_packet"](KEY, 78, 12.5, None, None, visible=False)
    assert lost == pl.encode_packet(KEY, 78, 12.5, None, visible=False)


def test_decode_errors_name_the_problem():
    good = packet(1)
    with pytest.raises(pl.MalformedPacket, match="116 bytes, got 115"):
        pl.decode_packet(KEY, good[:-1])
    with pytest.raises(pl.MalformedPacket, match="bad magic"):
        pl.decode_packet(KEY, b"XX" + good[2:])
    with pytest.raises(pl.MalformedPacket, match="unsupported format version 2"):
        pl.decode_packet(KEY, resign(good[:2] + b"\x02" + good[3:84]))
    with pytest.raises(pl.BadSignature, match="HMAC-SHA256 mismatch"):
        pl.decode_packet(bytes(32), good)
    with pytest.raises(pl.MalformedPacket, match="reserved bits"):
        pl.decode_packet(KEY, resign(good[:3] + b"\x03" + good[4:84]))
    with pytest.raises(pl.MalformedPacket, match="quaternion is not unit"):
        pl.decode_packet(KEY, resign(good[:48] + struct.pack("<4d", 0, 0, 0, 1.1) + good[80:84]))
    with pytest.raises(pl.MalformedPacket, match="capture_time is not finite"):
        pl.decode_packet(KEY, resign(good[:16] + struct.pack("<d", math.nan) + good[24:84]))
    assert issubclass(pl.MalformedPacket, Urs6Error) and issubclass(pl.BadSignature, Urs6Error)


@pytest.mark.parametrize("key", [b"short", "a str key of 32 characters......", None])
def test_keys_must_be_bytes_of_at_least_16(key):
    with pytest.raises(InvalidInput, match="key"):
        pl.encode_packet(key, 1, T0, pin.SE3.Identity())
    with pytest.raises(InvalidInput, match="key"):
        pl.PoseReceiver(key)
    with pytest.raises(InvalidInput, match="key"):
        pl.PoseSender(("127.0.0.1", 9), key)


@pytest.mark.parametrize("args, kwargs, match", [
    ((-1, T0, pin.SE3.Identity()), {}, "sequence"),
    ((2 ** 64, T0, pin.SE3.Identity()), {}, "sequence"),
    ((1, math.inf, pin.SE3.Identity()), {}, "capture_time"),
    ((1, T0, pin.SE3.Identity()), {"marker_id": 70000}, "marker_id"),
    ((1, T0, pin.SE3.Identity()), {"quality": -1.0}, "quality"),
    ((1, T0, None), {}, "needs a pose"),
    ((1, T0, np.eye(3)), {}, "4x4"),
    ((1, T0, np.diag([1.0, 1.0, -1.0, 1.0])), {}, "orthonormal"),
])
def test_encode_refuses_bad_fields(args, kwargs, match):
    with pytest.raises(InvalidInput, match=match):
        pl.encode_packet(KEY, *args, **kwargs)


# --------------------------------------------------------------------------- sockets

def test_defaults_bind_loopback_and_never_block(rx, tx):
    assert rx.socket.getsockname()[0] == "127.0.0.1" and rx.socket.getsockname()[1] != 0
    assert rx.address == rx.socket.getsockname()
    assert tx.socket.getsockname()[0] == "127.0.0.1"
    assert rx.socket.gettimeout() == 0.0 and tx.socket.gettimeout() == 0.0     # non-blocking
    assert rx.poll() is None and rx.counters.received == 0                     # empty: returns at once
    with pytest.raises(InvalidInput, match="default source 127.0.0.1 cannot work"):
        pl.PoseSender(("192.0.2.1", 5000), KEY)


def test_pose_round_trip_over_udp(rx, tx, clock, rng):
    for k in range(20):
        pose = pose_of(rng)
        clock.t = T0 + k * 0.03125
        seq = tx.send(pose, marker_id=5, quality=0.5)
        got = deliver(rx, 1)
        assert got == [rx.latest] and rx.latest.sequence == seq
        assert rx.latest.capture_time == clock.t and rx.latest.marker_id == 5 and rx.latest.quality == 0.5
        assert np.abs(rx.latest.pose.homogeneous - pose.homogeneous).max() <= 1e-12
    assert rx.counters.accepted == 20 and tx.sent == 20 and tx.dropped == 0


def test_loss_is_tolerated_and_gaps_are_accepted_in_order(rx, raw):
    for seq in (1, 2, 5, 9, 1000):
        accepted_one(rx, raw, seq)
    assert rx.counters.accepted == 5 and rx.counters.out_of_order == 0


def test_reordered_duplicated_and_replayed_packets_are_dropped(rx, raw, clock):
    old = [packet(seq, T0 - 0.01 * (20 - seq)) for seq in range(10, 21)]
    for p in old:
        raw(p)
    deliver(rx, len(old))
    latest = rx.latest
    assert latest.sequence == 20 and rx.counters.accepted == 11
    raw(packet(15))                        # reordered: an older number after a newer one
    raw(old[-1])                           # duplicated
    for p in old:                          # replayed
        raw(p)
    deliver(rx, 2 + len(old))
    assert rx.latest is latest and rx.counters.out_of_order == 2 + len(old)
    # a receiver that lost its memory (restarted controller): the replays are stale by then
    clock.t = T0 + 1.0
    rx.reset()
    for p in old:
        raw(p)
    deliver(rx, len(old))
    assert rx.latest is None and rx.counters.stale == len(old)


def test_garbage_truncated_and_oversize_datagrams_are_malformed(rx, raw, rng):
    latest = accepted_one(rx, raw, 1)
    good = packet(2)
    bad = [b"", b"U", b"U6\x01", good[:-1], good[:84], good + b"\x00", good * 2, bytes(5000),
           rng.bytes(116), b"XX" + good[2:], resign(good[:2] + b"\x09" + good[3:84]),          # version 9
           resign(good[:3] + b"\x80" + good[4:84]),                                           # reserved flag
           resign(good[:48] + struct.pack("<4d", 0.0, 0.0, 0.0, 0.5) + good[80:84]),          # non-unit q
           resign(good[:80] + struct.pack("<f", -1.0))]                                       # quality < 0
    for d in bad:
        raw(d)
    deliver(rx, len(bad))
    assert rx.counters.malformed == len(bad) and rx.latest is latest
    raw(good)                                  # the link still works
    deliver(rx, 1)
    assert rx.latest.sequence == 2


def test_forged_and_corrupted_packets_are_unauthenticated(rx, raw):
    latest = accepted_one(rx, raw, 1)
    forged = [packet(seq, key=b"another key of 32 bytes........."[:32]) for seq in (2, 3)]
    good = packet(4)
    flipped = [good[:i] + bytes([good[i] ^ (1 << (i % 8))]) + good[i + 1:] for i in range(len(good))]
    for d in forged + flipped:
        raw(d)
    deliver(rx, len(forged) + len(flipped))
    c = rx.counters
    assert rx.latest is latest and c.accepted == 1
    assert c.malformed == 3                    # the flips in magic (2 bytes) and version: refused before the HMAC
    assert c.unauthenticated == len(forged) + len(flipped) - 3


def test_stale_and_future_packets_are_dropped(rx, raw, clock):
    latest = accepted_one(rx, raw, 1)
    raw(packet(2, T0 - 0.25))                  # exactly max_age old: still accepted
    deliver(rx, 1)
    assert rx.latest.sequence == 2
    latest = rx.latest
    raw(packet(3, T0 - 0.25 - 2 ** -20))       # older than max_age
    raw(packet(4, T0 + 0.0078125))             # 7.8 ms ahead: within max_future, accepted
    deliver(rx, 2)
    assert rx.counters.stale == 1 and rx.latest.sequence == 4
    latest = rx.latest
    raw(packet(5, T0 + 0.015625))              # 15.6 ms ahead of now
    deliver(rx, 1)
    assert rx.counters.from_future == 1 and rx.latest is latest
    clock.t = T0 + 0.015625                    # the same packet is fine once now has caught up
    raw(packet(5, T0 + 0.015625))
    deliver(rx, 1)
    assert rx.latest.sequence == 5


def test_a_sender_that_stops_makes_fresh_false(rx, tx, clock, rng):
    assert not rx.fresh() and rx.age() == math.inf
    for k in range(10):                        # 32 Hz, then the vision process stops
        clock.t = T0 + k / 32
        tx.send(pose_of(rng))
        deliver(rx, 1)
        assert rx.fresh()
    last = clock.t
    for dt in (0.0, 0.125, 0.25):
        assert rx.fresh(last + dt) and rx.age(last + dt) == dt
    clock.t = last + 0.25 + 2 ** -20
    assert rx.poll() is None and not rx.fresh() and rx.age() > rx.max_age
    clock.t += 1.0
    tx.send(pose_of(rng))                      # it comes back
    deliver(rx, 1)
    assert rx.fresh()


def test_a_lost_marker_makes_fresh_false_without_a_pose(rx, tx, clock, rng):
    tx.send(pose_of(rng))
    deliver(rx, 1)
    assert rx.fresh()
    tx.send(None, visible=False)
    deliver(rx, 1)
    assert not rx.fresh() and rx.latest.pose is None and rx.counters.marker_lost == 1
    assert rx.counters.accepted == 2


def test_poll_reads_a_bounded_number_per_call(clock):
    with pl.PoseReceiver(KEY, max_packets=3, clock=clock) as rx, pl.PoseSender(rx.address, KEY, clock=clock) as tx:
        for _ in range(10):
            tx.send(pin.SE3.Identity())
        per_poll = []
        for _ in range(100):
            if rx.counters.received == 10:
                break
            select.select([rx.socket], [], [], 0.1)
            before = rx.counters.received
            rx.poll()
            per_poll.append(rx.counters.received - before)
        assert rx.counters.received == rx.counters.accepted == 10
        assert max(per_poll) <= 3 and len(per_poll) >= 4


def test_sender_numbers_increase_and_a_restarted_sender_continues_above(rx, clock):
    with pl.PoseSender(rx.address, KEY, clock=clock) as a:
        seqs = [a.send(pin.SE3.Identity()) for _ in range(5)]
        assert seqs == list(range(int(T0 * 1e6), int(T0 * 1e6) + 5)) and a.next_sequence == seqs[-1] + 1
        deliver(rx, 5)
    clock.t += 1e-3                            # restarted a millisecond later: numbers above the old ones
    with pl.PoseSender(rx.address, KEY, clock=clock) as b:
        assert b.send(pin.SE3.Identity()) > seqs[-1]
        deliver(rx, 1)
    assert rx.counters.accepted == 6 and rx.counters.out_of_order == 0
    with pl.PoseSender(rx.address, KEY, clock=clock, start_sequence=0) as c:    # without that: refused
        c.send(pin.SE3.Identity())
        deliver(rx, 1)
    assert rx.counters.out_of_order == 1


def test_closed_ends_refuse_to_work(clock):
    with pl.PoseReceiver(KEY, clock=clock) as rx:
        with pl.PoseSender(rx.address, KEY, clock=clock) as tx:
            pass
        assert tx.socket.fileno() == -1
        with pytest.raises(pl.PoseLinkError, match="closed"):
            tx.send(pin.SE3.Identity())
    assert rx.socket.fileno() == -1
    with pytest.raises(pl.PoseLinkError, match="closed"):
        rx.poll()
    rx.close()                                 # twice is fine
