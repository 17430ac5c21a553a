"""The failure bundle of a mission (issue 14), ROS-free parts: the sim-time tail buffer of
the bag, the WARN+ log collector, the projected map as PNG, the bundle's fixed file names.

The node `scripts/mission_evidence` feeds these from the mission's topics and writes the
bundle when the supervisor asks (docs/mission.md, "Failure bundle").
"""
import collections
import struct
import zlib

BUNDLE_DIR = "bundle"
BAG = "mission_tail.bag"  # the last window_s of sim time of the low-rate topics
OCTOMAP = "octomap.bt"  # the mapper's final OctoMap (~save_map)
MAP_PNG = "projected_map.png"  # the final projected_map, map_server's colours
MAP_YAML = "projected_map.yaml"  # map_server's description of the PNG (resolution, origin)
PARAMS = "params.yaml"  # the whole parameter server of the mission
SCENARIO = "scenario.yaml"  # a copy of the scenario file
WARNINGS = "warnings.log"  # every node's log lines at WARN or above (/rosout_agg)
MANIFEST = "manifest.json"  # what was collected: window, topics, counts, anything missing

# The low-rate topics of the bag (no images, clouds or maps unless ~extra_topics asks).
DEFAULT_TOPICS = ("odom", "plan", "frontiers", "victims/tracks", "controller/status", "mission/status",
                  "sim/status")

# rosgraph_msgs/Log levels
LEVELS = {1: "DEBUG", 2: "INFO", 4: "WARN", 8: "ERROR", 16: "FATAL"}
WARN = 4


def first_field_is_header(definition):
    """True when the first field (not a constant, not a comment) of a message definition is
    a std_msgs/Header: its serialised stamp is then bytes 4..12 (seq, secs, nsecs)."""
    for line in definition.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        if line.startswith("=" * 10):  # the end of the main definition
            return False
        parts = line.split()
        if len(parts) >= 2 and "=" in line.split(None, 1)[1]:
            continue  # a constant
        return parts[0] in ("Header", "std_msgs/Header")
    return False


def header_stamp_ns(data):
    """The header stamp [ns] of a serialised message whose first field is a Header."""
    if len(data) < 12:
        return None
    secs, nsecs = struct.unpack_from("<II", data, 4)
    return secs * 1000000000 + nsecs


def record_stamp_ns(header_ns, arrival_ns, repeat=False, ahead_s=10.0):
    """The sim time a message is kept (and bagged) at: its header stamp; the sim time it
    arrived at when it has no header stamp, when it is a `repeat` (the same message as its
    topic's last one, stamp included, but for the header's seq: the plan in force,
    republished with its first stamp), or when its stamp is more than ahead_s newer than
    the arrival (nonsense); the header stamp when no clock has been received yet. How late a
    message arrives does not matter (a node under load takes its queue late: that is still
    the stamp's data), nor does a new message carrying the stamp of the one before (the
    final mission/status, published in the step of the last RUNNING one)."""
    if not header_ns:
        return arrival_ns
    if arrival_ns <= 0:
        return header_ns
    if repeat:
        return arrival_ns
    if header_ns > arrival_ns + ahead_s * 1e9:
        return arrival_ns
    return header_ns


def is_repeat(data, previous):
    """True when the serialised message `data` equals `previous` (its topic's last one, or
    None) after the header's seq (bytes 0..4)."""
    return previous is not None and len(data) == len(previous) and data[4:] == previous[4:]


Entry = collections.namedtuple("Entry", "topic stamp_ns data conn")


class TailBuffer:
    """Messages of the last `window_s` of sim time (by header stamp), at most `max_bytes`.

    `add` appends in arrival order and drops from the front what is older than the newest
    stamp minus the window (plus `slack_s`, for topics that arrive a little late) or beyond
    the byte cap; `tail(t_end)` is the window (t_end - window_s, t_end] in stamp order."""

    def __init__(self, window_s=60.0, max_bytes=32 * 1024 * 1024, slack_s=2.0):
        if not window_s > 0:
            raise ValueError("window_s must be > 0 (got %r)" % window_s)
        if not max_bytes > 0:
            raise ValueError("max_bytes must be > 0 (got %r)" % max_bytes)
        self.window_ns = int(round(window_s * 1e9))
        self.slack_ns = int(round(slack_s * 1e9))
        self.max_bytes = int(max_bytes)
        self.entries = collections.deque()
        self.bytes = 0
        self.newest_ns = 0
        self.received = collections.Counter()
        self.evicted_for_size = 0

    def add(self, topic, stamp_ns, data, conn):
        self.entries.append(Entry(topic, stamp_ns, data, conn))
        self.bytes += len(data)
        self.received[topic] += 1
        self.newest_ns = max(self.newest_ns, stamp_ns)
        keep_from = self.newest_ns - self.window_ns - self.slack_ns
        while self.entries and (self.entries[0].stamp_ns < keep_from or self.bytes > self.max_bytes):
            old = self.entries.popleft()
            self.bytes -= len(old.data)
            if old.stamp_ns >= keep_from:
                self.evicted_for_size += 1

    def tail(self, t_end_ns=None):
        end = self.newest_ns if t_end_ns is None else t_end_ns
        start = end - self.window_ns
        out = [e for e in self.entries if start < e.stamp_ns <= end]
        out.sort(key=lambda e: e.stamp_ns)  # stable: arrival order on equal stamps
        return out


class LogCollector:
    """Log lines at WARN or above, at most max_lines: the first quarter and the last three
    quarters are kept, the number left out in between is reported."""

    def __init__(self, max_lines=2000, min_level=WARN):
        if max_lines < 4:
            raise ValueError("max_lines must be >= 4 (got %r)" % max_lines)
        self.head_n = max_lines // 4
        self.head = []
        self.tail = collections.deque(maxlen=max_lines - self.head_n)
        self.seen = 0
        self.min_level = min_level

    def add(self, level, line):
        if level < self.min_level:
            return
        self.seen += 1
        if len(self.head) < self.head_n:
            self.head.append(line)
        else:
            self.tail.append(line)

    def lines(self):
        left_out = self.seen - len(self.head) - len(self.tail)
        mid = ["... %d lines left out ..." % left_out] if left_out > 0 else []
        return self.head + mid + list(self.tail)


MAX_LINE_CHARS = 1000


def format_log(stamp_s, level, node, file, function, line, text):
    """One line as rosout.log has it: sim time, level, node, source, message (newlines
    escaped; at most MAX_LINE_CHARS characters)."""
    out = "%.6f %s %s [%s:%d(%s)] %s" % (stamp_s, LEVELS.get(level, str(level)), node, file, line, function,
                                        text.replace("\n", "\\n"))
    return out if len(out) <= MAX_LINE_CHARS else out[:MAX_LINE_CHARS - 3] + "..."


def grid_png(width, height, data):
    """PNG bytes of an occupancy grid (row-major int8, row 0 at the bottom as in
    nav_msgs/OccupancyGrid) in map_server's colours: unknown 205, free 254, occupied 0,
    values in between grey (100 - v) / 100 * 254; north up."""
    if width <= 0 or height <= 0 or len(data) != width * height:
        raise ValueError("grid %dx%d with %d cells" % (width, height, len(data)))
    lut = bytearray(256)
    for v in range(-128, 128):
        if v < 0 or v > 100:
            g = 205
        else:
            g = int(round((100 - v) / 100.0 * 254))
        lut[v & 0xFF] = g
    if isinstance(data, (bytes, bytearray)):
        raw = bytes(data)
    else:  # genpy gives int8[] as a tuple of ints
        raw = struct.pack("%db" % len(data), *data)
    grey = raw.translate(bytes(lut))
    rows = bytearray()
    for r in range(height - 1, -1, -1):  # top row of the image = the grid's last row (north)
        rows.append(0)  # filter: none
        rows += grey[r * width:(r + 1) * width]

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b""))


def grid_yaml(resolution, origin_x, origin_y, origin_yaw=0.0):
    """map_server's YAML for MAP_PNG."""
    return ("image: %s\nresolution: %r\norigin: [%r, %r, %r]\nnegate: 0\noccupied_thresh: 0.65\n"
            "free_thresh: 0.196\n" % (MAP_PNG, resolution, origin_x, origin_y, origin_yaw))
