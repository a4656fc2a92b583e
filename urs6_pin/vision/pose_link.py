"""UDP pose link from the vision process to the controller: signed, sequenced, time-stamped packets.

The vision process (camera, ArUco detection; paper sec. 7.3) sends one packet
per detection with :class:`PoseSender`; the control loop calls
:meth:`PoseReceiver.poll` once per tick, which drains the socket without
blocking and keeps the newest valid sample.  Packets that are malformed,
unauthenticated, out of order (duplicates and replays among them), stale or
from the future never change the receiver's ``latest`` sample; each kind is
counted.  When the vision process stops, :meth:`PoseReceiver.fresh` turns
False ``max_age`` after the last capture: that is the controller's signal to
hold.

Packet format, version 1 (little-endian, no padding; 116 bytes)

    ======  ====  ======  ================  =======================================================
    offset  size  type    field             meaning
    ======  ====  ======  ================  =======================================================
    0       2     bytes   magic             ``b"U6"`` (0x55 0x36)
    2       1     u8      version           1
    3       1     u8      flags             bit 0: marker visible (1) or lost (0); bits 1-7 zero
    4       2     u16     marker_id         ArUco id of the marker
    6       2     u16     reserved          zero
    8       8     u64     sequence          sender's packet number, increasing by 1 a packet
    16      8     f64     capture_time      s, when the image was taken, on the shared clock
    24      24    3 f64   position          m, marker origin in the camera frame (x, y, z)
    48      32    4 f64   quaternion        marker orientation in the camera frame (x, y, z, w), unit
    80      4     f32     quality           reprojection error, px, >= 0; NaN when unknown
    84      32    bytes   hmac              HMAC-SHA256 over bytes 0-83 with the shared key
    ======  ====  ======  ================  =======================================================

    The pose is ``x_C = R(quaternion) x_M + position``: the marker frame M in
    the camera frame C.  When the marker is lost (flags bit 0 clear) the pose
    fields are ignored; the sender writes position 0 and quaternion (0, 0, 0, 1).

Shared key
    Bytes, at least 16 (``generate_key()`` gives 32 random ones), known to both
    processes and nobody else (a file readable only by the user running them).
    The receiver compares the HMAC with ``hmac.compare_digest``.

Clock
    ``capture_time`` is read from a clock both ends share: the ``clock``
    callable of sender and receiver, ``time.time`` by default (seconds since
    the UNIX epoch; the same clock for two processes on one machine; across
    machines it needs NTP or PTP to well below ``max_age``).

Receiver checks, in this order (the first that fails names the counter)
    ``malformed``: size other than 116 (oversize included), wrong magic or
    version; then ``unauthenticated``: HMAC mismatch (wrong key, any flipped
    byte); then ``malformed`` again for an authentic packet with reserved bits
    set or non-finite, non-unit or negative fields; ``out_of_order``: sequence
    <= the last accepted one; ``stale``: ``now - capture_time > max_age``;
    ``from_future``: ``capture_time - now > max_future``.  Otherwise
    ``accepted`` (and ``marker_lost`` too when flags bit 0 is clear).

Sequence numbers
    :class:`PoseSender` starts at ``int(clock() * 1e6)`` (the clock in
    microseconds) and adds 1 a packet, so a restarted sender continues above
    the numbers it used before, as long as it sends less than one packet a
    microsecond and the clock does not step back.  :meth:`PoseReceiver.reset`
    forgets the last accepted number (e.g. after the operator restarted the
    vision process with a clock that stepped back).

Addresses
    IPv4 UDP.  The receiver binds ``127.0.0.1`` (port 0: the OS picks a free one,
    ``receiver.address`` tells which) unless told otherwise; the sender binds
    ``127.0.0.1`` too and refuses a non-loopback destination unless given a
    ``source`` address to send from.

Cost per tick: one non-blocking ``recv_into`` (the empty socket raises
BlockingIOError), plus per packet a ``struct.unpack_from`` and one
``hmac.digest``; see ``benchmarks/bench_pose_link.py``.
"""
from __future__ import annotations

import hmac
import ipaddress
import math
import secrets
import socket
import struct
import time
from dataclasses import dataclass, fields

import numpy as np
import pinocchio as pin

from urs6_pin.exceptions import InvalidInput, Urs6Error

__all__ = [
    "FORMAT_VERSION",
    "MAGIC",
    "PACKET_SIZE",
    "FIELDS",
    "PoseLinkError",
    "MalformedPacket",
    "BadSignature",
    "PoseSample",
    "LinkCounters",
    "screen_sample",
    "generate_key",
    "encode_packet",
    "decode_packet",
    "PoseSender",
    "PoseReceiver",
]

MAGIC = b"U6"
FORMAT_VERSION = 1
FLAG_VISIBLE = 0x01
MIN_KEY_BYTES = 16

#: (name, offset, struct code) of every field, in order; the module docstring and docs/pose_link.md show them.
FIELDS = (
    ("magic", 0, "2s"),
    ("version", 2, "B"),
    ("flags", 3, "B"),
    ("marker_id", 4, "H"),
    ("reserved", 6, "H"),
    ("sequence", 8, "Q"),
    ("capture_time", 16, "d"),
    ("position", 24, "3d"),
    ("quaternion", 48, "4d"),
    ("quality", 80, "f"),
    ("hmac", 84, "32s"),
)
_BODY = struct.Struct("<" + "".join(code for name, _, code in FIELDS if name != "hmac"))
BODY_SIZE = _BODY.size                  # 84: the bytes the HMAC covers
PACKET_SIZE = BODY_SIZE + 32            # 116
_RECV_BUFFER = 2048                     # larger than any valid packet: longer datagrams are counted malformed
QUATERNION_TOL = 1e-6                   # | |q| - 1 | allowed in a packet


class PoseLinkError(Urs6Error):
    """A pose packet was refused, or the link was used wrongly (e.g. after close)."""


class MalformedPacket(PoseLinkError, ValueError):
    """The datagram is not a valid packet: size, magic, version, reserved bits or field values."""


class BadSignature(PoseLinkError):
    """The packet's HMAC-SHA256 does not match the shared key: forged, corrupted or another key."""


@dataclass(frozen=True, slots=True)
class PoseSample:
    """One decoded packet.  ``pose``: the marker in the camera frame (``pin.SE3``), None when the marker
    is lost; ``capture_time`` s on the shared clock; ``quality`` reprojection error in px (NaN unknown)."""

    sequence: int
    capture_time: float
    marker_id: int
    visible: bool
    pose: pin.SE3 | None
    quality: float


@dataclass(slots=True)
class LinkCounters:
    """Datagrams seen by a :class:`PoseReceiver`, by outcome (each datagram lands in exactly one of
    accepted, malformed, unauthenticated, out_of_order, stale, from_future; ``marker_lost`` counts the
    accepted ones whose marker was not visible)."""

    received: int = 0
    accepted: int = 0
    malformed: int = 0
    unauthenticated: int = 0
    out_of_order: int = 0
    stale: int = 0
    from_future: int = 0
    marker_lost: int = 0

    def as_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def screen_sample(counters: LinkCounters, sample: PoseSample, now: float, last_sequence: int, *,
                  max_age: float, max_future: float) -> bool:
    """True if a decoded ``sample`` may become the receiver's ``latest``: its
    sequence is above ``last_sequence``, it was captured at most ``max_age`` s
    before ``now`` and at most ``max_future`` s after it (times in s on the
    shared clock).  Counts the outcome in ``counters`` (one of accepted,
    out_of_order, stale, from_future; ``marker_lost`` as well for an accepted
    sample whose marker was not visible); ``received`` is the caller's."""
    if sample.sequence <= last_sequence:
        counters.out_of_order += 1
    elif now - sample.capture_time > max_age:
        counters.stale += 1
    elif sample.capture_time - now > max_future:
        counters.from_future += 1
    else:
        counters.accepted += 1
        counters.marker_lost += not sample.visible
        return True
    return False


def generate_key() -> bytes:
    """32 random bytes (``secrets.token_bytes``) to share between sender and receiver."""
    return secrets.token_bytes(32)


def _check_key(key) -> bytes:
    if not isinstance(key, (bytes, bytearray)):
        raise InvalidInput(f"the pose-link key must be bytes, got {type(key).__name__}")
    if len(key) < MIN_KEY_BYTES:
        raise InvalidInput(f"the pose-link key must be at least {MIN_KEY_BYTES} bytes, got {len(key)} "
                           f"(generate_key() gives 32 random bytes)")
    return bytes(key)


def encode_packet(key: bytes, sequence: int, capture_time: float, pose=None, *, marker_id: int = 0,
                  visible: bool = True, quality: float = math.nan) -> bytes:
    """The 116-byte packet (format in the module docstring) of the marker ``pose`` in the camera frame
    (``pin.SE3`` or 4x4; may be None when ``visible`` is False), signed with ``key``."""
    key = _check_key(key)
    if not (isinstance(sequence, int) and 0 <= sequence < 2 ** 64):
        raise InvalidInput(f"sequence must be an integer in [0, 2^64), got {sequence!r}")
    capture_time = float(capture_time)
    if not math.isfinite(capture_time):
        raise InvalidInput(f"capture_time must be finite (s), got {capture_time!r}")
    if not (isinstance(marker_id, int) and 0 <= marker_id < 2 ** 16):
        raise InvalidInput(f"marker_id must be an integer in [0, 65535], got {marker_id!r}")
    quality = float(quality)
    if not (math.isnan(quality) or 0.0 <= quality < math.inf):
        raise InvalidInput(f"quality must be a reprojection error >= 0 px or NaN, got {quality!r}")
    if visible:
        if pose is None:
            raise InvalidInput("a visible marker needs a pose")
        M = np.asarray(pose.homogeneous if isinstance(pose, pin.SE3) else pose, dtype=float)
        if M.shape != (4, 4) or not np.isfinite(M).all():
            raise InvalidInput(f"pose must be a pin.SE3 or a finite 4x4 matrix, got shape {M.shape}")
        R = M[:3, :3]
        if not np.abs(R.T @ R - np.eye(3)).max() < 1e-9 or np.linalg.det(R) < 0:
            raise InvalidInput("pose rotation is not a proper orthonormal matrix")
        q = pin.Quaternion(R).coeffs()
        x, y, z, w = (-q if q[3] < 0 else q) / np.linalg.norm(q)
        px, py, pz = M[:3, 3]
    else:
        px = py = pz = x = y = z = 0.0
        w = 1.0
    body = _BODY.pack(MAGIC, FORMAT_VERSION, FLAG_VISIBLE if visible else 0, marker_id, 0, sequence,
                      capture_time, px, py, pz, x, y, z, w, quality)
    return body + hmac.digest(key, body, "sha256")


def decode_packet(key: bytes, data) -> PoseSample:
    """The sample of a packet, or :class:`MalformedPacket` / :class:`BadSignature` saying what is wrong.
    ``data``: bytes-like (a memoryview of a receive buffer is fine)."""
    return _decode(_check_key(key), memoryview(data))


def _decode(key: bytes, data: memoryview) -> PoseSample:
    n = len(data)
    if n != PACKET_SIZE:
        raise MalformedPacket(f"a version-{FORMAT_VERSION} pose packet has {PACKET_SIZE} bytes, got {n}")
    if data[:2] != MAGIC:
        raise MalformedPacket(f"bad magic {bytes(data[:2])!r} (expected {MAGIC!r})")
    if data[2] != FORMAT_VERSION:
        raise MalformedPacket(f"unsupported format version {data[2]} (this receiver reads {FORMAT_VERSION})")
    body = data[:BODY_SIZE]
    if not hmac.compare_digest(hmac.digest(key, body, "sha256"), data[BODY_SIZE:]):
        raise BadSignature("HMAC-SHA256 mismatch: packet forged, corrupted or signed with another key")
    (_, _, flags, marker_id, reserved, seq, t, px, py, pz, x, y, z, w, quality) = _BODY.unpack_from(data)
    if flags & ~FLAG_VISIBLE or reserved:
        raise MalformedPacket(f"reserved bits set (flags 0x{flags:02x}, reserved 0x{reserved:04x})")
    if not math.isfinite(t):
        raise MalformedPacket(f"capture_time is not finite ({t!r})")
    if not (math.isnan(quality) or 0.0 <= quality < math.inf):
        raise MalformedPacket(f"quality must be >= 0 px or NaN, got {quality!r}")
    visible = bool(flags & FLAG_VISIBLE)
    pose = None
    if visible:
        if not all(map(math.isfinite, (px, py, pz, x, y, z, w))):
            raise MalformedPacket("pose fields are not finite")
        norm = math.sqrt(x * x + y * y + z * z + w * w)
        if abs(norm - 1.0) > QUATERNION_TOL:
            raise MalformedPacket(f"quaternion is not unit (norm {norm:.9g})")
        pose = pin.SE3(pin.Quaternion(w / norm, x / norm, y / norm, z / norm).toRotationMatrix(),
                       np.array([px, py, pz]))
    return PoseSample(seq, t, marker_id, visible, pose, quality)


def _ipv4(address, what: str):
    try:
        host, port = address
        ipaddress.IPv4Address(host if host else "0.0.0.0")
        port = int(port)
    except (TypeError, ValueError) as e:
        raise InvalidInput(f"{what} must be an (IPv4 address, port) pair, got {address!r}") from e
    if not 0 <= port < 65536:
        raise InvalidInput(f"{what} port must be in [0, 65535], got {port}")
    return host, port


class PoseSender:
    """The vision process's end: ``send(pose, capture_time)`` signs and sends one packet.

    ``address``: (IPv4, port) of the receiver.  ``source``: where to send
    from, ``("127.0.0.1", 0)`` by default, which only reaches loopback
    destinations (a non-loopback ``address`` needs an explicit ``source``,
    e.g. ``("0.0.0.0", 0)``).  ``start_sequence``: None starts at the clock in
    microseconds (see the module docstring).  The socket is non-blocking: a
    packet the OS cannot queue is dropped and counted in ``dropped``
    (the receiver copes with loss).  Use as a context manager or call close().
    """

    def __init__(self, address, key: bytes, *, source=None, clock=time.time, start_sequence: int | None = None):
        self.key = _check_key(key)
        self.address = _ipv4(address, "address")
        if source is None:
            if not ipaddress.IPv4Address(self.address[0]).is_loopback:
                raise InvalidInput(f"sending to {self.address[0]} from the default source 127.0.0.1 cannot work; "
                                   f"pass source=('0.0.0.0', 0) or the address of the interface to send from")
            source = ("127.0.0.1", 0)
        source = _ipv4(source, "source")
        self.clock = clock
        self._seq = int(clock() * 1e6) if start_sequence is None else int(start_sequence)
        self.dropped = 0
        self.sent = 0
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self._sock.bind(source)
            self._sock.setblocking(False)
        except OSError:
            self._sock.close()
            raise

    @property
    def socket(self) -> socket.socket:
        return self._sock

    @property
    def next_sequence(self) -> int:
        return self._seq

    def send(self, pose, capture_time: float | None = None, marker_id: int = 0, visible: bool = True,
             quality: float = math.nan) -> int | None:
        """Send the marker ``pose`` (camera frame; None when lost, with ``visible=False``) captured at
        ``capture_time`` (s, shared clock; None: ``clock()`` now).  Returns the sequence number used, or
        None if the OS dropped the packet (its number is not reused)."""
        if self._sock.fileno() < 0:
            raise PoseLinkError("this PoseSender is closed")
        t = self.clock() if capture_time is None else capture_time
        seq = self._seq
        data = encode_packet(self.key, seq, t, pose, marker_id=marker_id, visible=visible, quality=quality)
        self._seq += 1
        try:
            self._sock.sendto(data, self.address)
        except BlockingIOError:
            self.dropped += 1
            return None
        self.sent += 1
        return seq

    def close(self) -> None:
        self._sock.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class PoseReceiver:
    """The controller's end: a non-blocking UDP socket drained by :meth:`poll` each tick.

    ``key``: the shared key (bytes, >= 16).  ``bind``: ``("127.0.0.1", 0)`` by
    default (port 0: a free port, see ``address``); another address only if
    given.  ``max_age`` (s, default 0.2: a 30 Hz camera plus detection
    latency stays well within it): older samples are stale and ``fresh`` is
    False.  ``max_future`` (s, default 0.01): how far a capture time may lie
    ahead of ``now`` (the tick's time is read before the packet arrives).
    ``max_packets`` per poll (default 64) bounds the time one tick spends;
    what is left waits for the next tick.  ``clock``: the shared clock, used
    when ``now`` is not given.  Use as a context manager or call close().
    """

    def __init__(self, key: bytes, bind=("127.0.0.1", 0), *, max_age: float = 0.2, max_future: float = 0.01,
                 max_packets: int = 64, clock=time.time):
        self.key = _check_key(key)
        if not (max_age > 0 and math.isfinite(max_age)) or not (max_future >= 0 and math.isfinite(max_future)):
            raise InvalidInput(f"max_age must be > 0 s and max_future >= 0 s, got {max_age!r}, {max_future!r}")
        if not (isinstance(max_packets, int) and max_packets >= 1):
            raise InvalidInput(f"max_packets must be a positive integer, got {max_packets!r}")
        self.max_age, self.max_future, self.max_packets = float(max_age), float(max_future), max_packets
        self.clock = clock
        self.counters = LinkCounters()
        self.latest: PoseSample | None = None
        self.last_error: str | None = None
        self._last_seq = -1
        self._buf = bytearray(_RECV_BUFFER)
        self._view = memoryview(self._buf)
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self._sock.bind(_ipv4(bind, "bind"))
            self._sock.setblocking(False)
        except OSError:
            self._sock.close()
            raise

    @property
    def socket(self) -> socket.socket:
        return self._sock

    @property
    def address(self):
        """(host, port) the socket is bound to."""
        return self._sock.getsockname()

    def poll(self, now: float | None = None) -> PoseSample | None:
        """Read every waiting datagram (at most ``max_packets``) without blocking, validate each, and
        return the newest accepted one (None if none this call); ``latest`` keeps the newest ever."""
        if self._sock.fileno() < 0:
            raise PoseLinkError("this PoseReceiver is closed")
        if now is None:
            now = self.clock()
        c, view, key, newest = self.counters, self._view, self.key, None
        for _ in range(self.max_packets):
            try:
                n = self._sock.recv_into(self._buf)
            except (BlockingIOError, InterruptedError):
                break
            c.received += 1
            try:
                s = _decode(key, view[:n])
            except MalformedPacket as e:
                c.malformed += 1
                self.last_error = str(e)
                continue
            except BadSignature as e:
                c.unauthenticated += 1
                self.last_error = str(e)
                continue
            if screen_sample(c, s, now, self._last_seq, max_age=self.max_age, max_future=self.max_future):
                self._last_seq = s.sequence
                self.latest = newest = s
        return newest

    def age(self, now: float | None = None) -> float:
        """Seconds since the capture of ``latest`` (inf when nothing was accepted yet)."""
        if self.latest is None:
            return math.inf
        return (self.clock() if now is None else now) - self.latest.capture_time

    def fresh(self, now: float | None = None) -> bool:
        """True when ``latest`` shows the marker and was captured at most ``max_age`` ago: track it;
        False: hold (vision stopped, lagging, or marker lost)."""
        return self.latest is not None and self.latest.visible and self.age(now) <= self.max_age

    def reset(self) -> None:
        """Forget the last accepted sequence number and sample (counters kept)."""
        self._last_seq = -1
        self.latest = None

    def close(self) -> None:
        self._sock.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
