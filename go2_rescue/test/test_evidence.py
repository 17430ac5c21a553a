#!/usr/bin/python3
"""Issue 14: the failure bundle and replay.

Offline: the bundle's tail buffer, log collector and PNG, the replay's comparison and its
input errors. End to end (mission.launch in lockstep at rtf 0, each mission on its own
master, as test_mission.py): a short-budget S1 trial that times out leaves a bundle (bag of
the named topics over the last window only, the mapper's .bt, a PNG, parameters, scenario,
WARN+ lines); a COMPLETED S1 trial leaves none; `replay` reproduces the timed-out trial
(exit 0), warns naming both code versions for a result of another version, and exits 1
naming the field for a tampered result."""
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import unittest
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # nosetests: no path adjustment
from test_mission import S1, Mission  # noqa: E402

from go2_rescue_eval import evidence as ev  # noqa: E402
from go2_rescue_eval import replay as rp  # noqa: E402
from go2_rescue_eval import results  # noqa: E402

BUDGET_S = 15.0
WINDOW_S = 10.0  # the failed trial's bag window: shorter than the trial, so the trimming shows
NAMED_TOPICS = {"/odom", "/plan", "/frontiers", "/victims/tracks", "/controller/status", "/mission/status"}
WARN_PROBE = """
import time, rospy
while True:
    try:
        rospy.init_node("warn_probe", disable_signals=True)
        break
    except Exception:
        time.sleep(0.2)
k = 0
while True:
    rospy.logwarn("warn_probe: evidence test line %d", k)
    k += 1
    time.sleep(0.2)
"""


def png_size_and_pixels(data):
    """(width, height, grey rows) of an 8-bit greyscale PNG without filters (ours)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w, h = 8, b"", None, None
    while pos < len(data):
        n = struct.unpack(">I", data[pos:pos + 4])[0]
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        crc = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]
        assert crc == zlib.crc32(kind + body) & 0xFFFFFFFF, kind
        if kind == b"IHDR":
            w, h = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    rows = [raw[r * (w + 1) + 1:(r + 1) * (w + 1)] for r in range(h)]
    return w, h, rows


class TestBundleParts(unittest.TestCase):
    def test_tail_buffer_keeps_the_window_in_stamp_order(self):
        b = ev.TailBuffer(window_s=10.0, max_bytes=1e9, slack_s=1.0)
        for k in range(0, 300):  # 30 s at 10 Hz, two topics, the second one arriving late
            b.add("/a", k * 100000000, b"x" * 10, "/a")
            if k >= 3:
                b.add("/b", (k - 3) * 100000000, b"y" * 10, "/b")
        tail = b.tail(29900000000)
        self.assertGreater(tail[0].stamp_ns, 19900000000 - 1)
        self.assertEqual(tail[-1].stamp_ns, 29900000000)
        self.assertEqual([e.stamp_ns for e in tail], sorted(e.stamp_ns for e in tail))
        self.assertEqual(sum(e.topic == "/a" for e in tail), 100)  # (19.9, 29.9]
        self.assertEqual(b.received["/a"], 300)
        self.assertEqual(b.evicted_for_size, 0)
        # everything older than the window and its slack is gone from memory (but what
        # arrived after a newer message, here /b 0.3 s late)
        self.assertGreaterEqual(min(e.stamp_ns for e in b.entries), 29900000000 - 11000000000 - 300000000)

    def test_record_stamp_is_the_header_stamp_unless_republished(self):
        self.assertEqual(ev.record_stamp_ns(5000000000, 5200000000), 5000000000)
        self.assertEqual(ev.record_stamp_ns(2000000000, 5200000000, True), 5200000000)  # republished plan
        self.assertEqual(ev.record_stamp_ns(2000000000, 5200000000), 2000000000)  # late, but new: its stamp
        self.assertEqual(ev.record_stamp_ns(0, 5200000000), 5200000000)  # no header / stamp 0
        self.assertEqual(ev.record_stamp_ns(None, 5200000000), 5200000000)
        self.assertEqual(ev.record_stamp_ns(5000000000, 0), 5000000000)  # no clock yet
        # a repeat is the same message but for the header's seq; a new message with the
        # previous one's stamp (the final mission/status, in the step of the last RUNNING
        # one) is not, and is kept at its stamp however late it arrives
        running, final = b"\x01\0\0\0" + b"S" * 8 + b"\x00", b"\x02\0\0\0" + b"S" * 8 + b"\x04"
        self.assertTrue(ev.is_repeat(b"\x09\0\0\0" + running[4:], running))
        self.assertFalse(ev.is_repeat(final, running))
        self.assertFalse(ev.is_repeat(running, None))
        self.assertFalse(ev.is_repeat(running + b"x", running))
        self.assertEqual(ev.record_stamp_ns(10 ** 18, 5200000000), 5200000000)  # nonsense stamp

    def test_tail_buffer_is_bounded_in_bytes(self):
        b = ev.TailBuffer(window_s=60.0, max_bytes=1000)
        for k in range(100):
            b.add("/a", k * 1000000, b"z" * 100, "/a")
        self.assertLessEqual(b.bytes, 1000)
        self.assertEqual(len(b.tail()), 10)
        self.assertEqual(b.evicted_for_size, 90)
        with self.assertRaisesRegex(ValueError, "window_s"):
            ev.TailBuffer(window_s=0)

    def test_header_detection_and_stamp(self):
        self.assertTrue(ev.first_field_is_header("# c\nuint8 A=1\nstd_msgs/Header header\nuint8 state\n"))
        self.assertTrue(ev.first_field_is_header("Header header\nfloat64 x"))
        self.assertFalse(ev.first_field_is_header("float64 x\nHeader header"))
        data = struct.pack("<III", 7, 12, 345) + b"rest"
        self.assertEqual(ev.header_stamp_ns(data), 12000000345)
        self.assertIsNone(ev.header_stamp_ns(b"short"))

    def test_log_collector_keeps_head_and_tail_of_warn_and_above(self):
        c = ev.LogCollector(max_lines=8)
        c.add(2, "info line")  # INFO: not kept
        for k in range(20):
            c.add(4 if k % 2 else 8, "line %d" % k)
        lines = c.lines()
        self.assertEqual(lines[:2], ["line 0", "line 1"])
        self.assertEqual(lines[2], "... 12 lines left out ...")
        self.assertEqual(lines[-1], "line 19")
        self.assertEqual(len(lines), 9)
        self.assertIn("WARN /n [f.cpp:3(fn)] hello", ev.format_log(1.5, 4, "/n", "f.cpp", "fn", 3, "hello"))
        long_line = ev.format_log(1.5, 8, "/n", "f.cpp", "fn", 3, "x\ny" * 1000)
        self.assertEqual(len(long_line), ev.MAX_LINE_CHARS)
        self.assertNotIn("\n", long_line)

    def test_grid_png_is_north_up_in_map_server_colours(self):
        w, h, rows = png_size_and_pixels(ev.grid_png(3, 2, [-1, 0, 100, 50, 0, 0]))
        self.assertEqual((w, h), (3, 2))
        self.assertEqual(list(rows[1]), [205, 254, 0])  # grid row 0 is the image's bottom row
        self.assertEqual(list(rows[0]), [127, 254, 254])
        with self.assertRaises(ValueError):
            ev.grid_png(3, 3, [0] * 4)

    def test_bundle_path_reads_the_supervisor_listing(self):
        d = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, d)
        os.makedirs(os.path.join(d, "bundle"))
        r = os.path.join(d, "result.json")
        self.assertEqual(results.bundle_path(r, {"bundle": {"dir": "bundle", "files": []}}),
                         os.path.join(d, "bundle"))


def _result_doc():
    return {"schema": results.SCHEMA, "complete": True, "scenario": "s1", "scenario_file": S1, "method": "sa",
            "seed": 1, "spawn_seed": 1, "outcome": "TIMED_OUT", "victims_total": 1, "victims_confirmed": 0,
            "first_victim_time_s": None, "mission_time_s": 15.0, "path_length_m": 2.5, "budget_s": 15.0,
            "runner": "ros", "trajectory": [[0.0, 1.0, 2.0, 0.0], [1.0, 1.5, 2.0, 0.1]], "wall_time_s": 3.0,
            "sim_mode": {"lockstep": True, "rtf": 0.0}, "version": "abc", "bundle": {"dir": "bundle", "files": []}}


class TestReplayOffline(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, self.dir)

    def write(self, doc, name="result.json"):
        p = os.path.join(self.dir, name)
        with open(p, "w") as f:
            f.write(doc if isinstance(doc, str) else json.dumps(doc))
        return p

    def test_compare_names_the_differing_fields_and_ignores_wall_clock_version_bundle(self):
        old = _result_doc()
        new = json.loads(json.dumps(old))
        new.update(wall_time_s=9.0, version="def", bundle={"dir": "bundle", "files": ["bundle/x"]})
        self.assertEqual(rp.compare(old, new)[0], [])
        new["path_length_m"] = 2.6
        new["trajectory"][1][2] = 2.5
        new["sim_mode"]["rtf"] = 1.0
        fields, by_field = rp.compare(old, new)
        self.assertEqual(fields, ["path_length_m", "trajectory", "sim_mode"])
        self.assertEqual(by_field["trajectory"][0][0], "trajectory[1][2]")
        self.assertEqual(rp.compare(old, new, ["sim_mode.rtf"])[0], ["path_length_m", "trajectory"])
        del new["trajectory"][1]
        self.assertIn(("trajectory.length", 2, 1), rp.compare(old, new)[1]["trajectory"])
        self.assertIn("path_length_m: recorded 2.5, replay 2.6", "\n".join(rp.describe(*rp.compare(old, new))))

    def test_bad_input_is_one_line_naming_the_file_or_field(self):
        cases = {"missing": (os.path.join(self.dir, "nope.json"), "nope.json: no such file"),
                 "corrupt": (self.write('{"schema": "go2_res', "c.json"), "c.json: not a usable result file"),
                 "gone": (self.write(dict(_result_doc(), scenario_file="/gone/s9.yaml"), "g.json"),
                          "field scenario_file: /gone/s9.yaml: no such file"),
                 "field": (self.write({k: v for k, v in _result_doc().items() if k != "runner"}, "f.json"),
                           "field runner is missing")}
        for what, (path, expect) in cases.items():
            p = subprocess.run([sys.executable, os.path.join(os.path.dirname(S1), "..", "scripts", "replay"), path],
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, rp.EXIT_BAD_INPUT, what + ": " + p.stderr)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
            self.assertIn(expect, p.stderr, what)
            self.assertEqual(p.stdout, "")


def _replay(result_path, out_dir):
    return subprocess.Popen([sys.executable, os.path.join(os.path.dirname(S1), "..", "scripts", "replay"),
                             result_path, "--out", out_dir, "--quiet"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


class TestBundleParameters(unittest.TestCase):
    def test_a_bad_bundle_parameter_ends_the_launch_naming_it(self):
        m = Mission(method="sa", budget_s=BUDGET_S, extra=["bundle_window_s:=-1"])
        self.addCleanup(m.close)
        m.wait(120)  # roslaunch exits 0 when a required node ends it
        log = m.tail(2000)
        self.assertIn("mission_evidence: ~window_s: must be > 0 (sim s) (got -1.0)", log)
        self.assertIn("REQUIRED process [mission_evidence", log)
        self.assertFalse(os.path.exists(os.path.join(m.dir, "result.json")))


class TestReplayInProcess(unittest.TestCase):
    def test_replay_of_an_inprocess_result_uses_mission_runner_and_its_overrides(self):
        d = tempfile.mkdtemp(prefix="go2_replay_ip_")
        self.addCleanup(shutil.rmtree, d, True)
        path = os.path.join(d, "result.json")
        run = subprocess.run(["rosrun", "go2_rescue", "mission_runner", "--scenario", S1, "--method", "ig",
                              "--seed", "4", "--spawn-seed", "7", "--budget-s", "8", "--out", path,
                              "--set", "planner/InformationGainScorer/w_info=1.5"],
                             capture_output=True, text=True, timeout=300)
        self.assertEqual(run.returncode, 0, run.stderr)
        with open(path) as f:
            doc = json.load(f)
        self.assertEqual(doc["runner"], "inprocess")
        p = subprocess.run([sys.executable, os.path.join(os.path.dirname(S1), "..", "scripts", "replay"), path],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("runner inprocess", p.stdout)
        self.assertIn("replay: IDENTICAL", p.stdout)
        # Made on another CPU type: still compared (here it is the same), with a warning naming both.
        self.assertIn("simd", doc["host"])
        other_host = dict(doc, host={"cpu": "Some Other CPU", "simd": "sse4.2"})
        other_path = os.path.join(d, "other_host.json")
        with open(other_path, "w") as f:
            json.dump(other_host, f)
        p = subprocess.run([sys.executable, os.path.join(os.path.dirname(S1), "..", "scripts", "replay"),
                            other_path], capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("replay: IDENTICAL", p.stdout)
        self.assertIn("made on Some Other CPU (sse4.2), this machine is %s (%s)"
                      % (doc["host"]["cpu"], doc["host"]["simd"]), p.stderr)
        doc["params"]["overrides"] = []  # without its override the trial is another one
        with open(path, "w") as f:
            json.dump(doc, f)
        p = subprocess.run([sys.executable, os.path.join(os.path.dirname(S1), "..", "scripts", "replay"), path],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, rp.EXIT_DIFFERENT, p.stdout + p.stderr)
        verdict = [ln for ln in p.stdout.splitlines() if ln.startswith("replay: DIFFERENT")]
        self.assertEqual(len(verdict), 1, p.stdout)
        self.assertIn("params", verdict[0].split(": ")[-1].split(", "))  # the weights differ


class TestBundleAndReplay(unittest.TestCase):
    """Two missions at once (a failed and a COMPLETED one), then three replays at once."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="go2_evidence_")
        cls.failed = Mission(method="sa", seed=1, budget_s=BUDGET_S, extra=["bundle_window_s:=%g" % WINDOW_S])
        cls.completed = Mission(method="nf", seed=1)
        probe = subprocess.Popen([sys.executable, "-c", WARN_PROBE], env=cls.failed.env, stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
        try:
            cls.failed.wait(300)
        finally:
            probe.kill()
            probe.wait()
        cls.failed_result = cls.failed.result()
        path = os.path.join(cls.failed.dir, "result.json")
        other = dict(cls.failed_result, version="0000000-other")
        tampered = dict(cls.failed_result, path_length_m=cls.failed_result["path_length_m"] + 1.0)
        cls.replays = {}
        for name, doc in (("same", None), ("other_version", other), ("tampered", tampered)):
            src = path
            if doc is not None:
                os.makedirs(os.path.join(cls.tmp, name))
                src = os.path.join(cls.tmp, name, "result.json")
                with open(src, "w") as f:
                    json.dump(doc, f, indent=1)
            out = os.path.join(cls.tmp, name, "replay")
            cls.replays[name] = (_replay(src, out), out)
        cls.completed.wait(400)
        cls.replay_out = {}
        deadline = time.time() + 300
        for name, (proc, out) in cls.replays.items():
            stdout, stderr = proc.communicate(timeout=max(1.0, deadline - time.time()))
            cls.replay_out[name] = (proc.returncode, stdout, stderr, out)

    @classmethod
    def tearDownClass(cls):
        cls.failed.close()
        cls.completed.close()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_failed_trial_leaves_a_bundle(self):
        r = self.failed_result
        self.assertEqual(r["outcome"], "TIMED_OUT", r["reason"])
        bundle = os.path.join(self.failed.dir, "bundle")
        names = [ev.BAG, ev.OCTOMAP, ev.MAP_PNG, ev.MAP_YAML, ev.PARAMS, ev.SCENARIO, ev.WARNINGS, ev.MANIFEST]
        self.assertEqual(r["bundle"], {"dir": "bundle", "files": sorted("bundle/" + n for n in names)})
        self.assertEqual(results.bundle_path(os.path.join(self.failed.dir, "result.json"), r), bundle)
        with open(os.path.join(bundle, ev.MANIFEST)) as f:
            manifest = json.load(f)
        self.assertEqual(manifest["errors"], [])

        # the bag: opens with `rosbag info` and the API, the named topics, the last window only
        info = subprocess.run(["rosbag", "info", "--yaml", os.path.join(bundle, ev.BAG)], capture_output=True,
                              text=True, timeout=60)
        self.assertEqual(info.returncode, 0, info.stderr)
        import rosbag
        import yaml
        with rosbag.Bag(os.path.join(bundle, ev.BAG)) as bag:
            topics = bag.get_type_and_topic_info().topics
            self.assertTrue(NAMED_TOPICS <= set(topics), sorted(topics))
            types = {t.msg_type for t in topics.values()}
            self.assertFalse(types & {"sensor_msgs/Image", "sensor_msgs/PointCloud2", "nav_msgs/OccupancyGrid"})
            start, end = bag.get_start_time(), bag.get_end_time()
            self.assertGreater(start, BUDGET_S - WINDOW_S - 1e-6)
            self.assertLess(start, BUDGET_S - WINDOW_S + 0.1)
            self.assertAlmostEqual(end, r["mission_time_s"], delta=1e-6)
            odom = [(msg.header.stamp, t) for _, msg, t in bag.read_messages(topics=["/odom"])]
            self.assertGreater(len(odom), 0.9 * WINDOW_S / 0.02)  # odom every lockstep period
            # recorded at its stamp, however late the node took it (every odom stamp is new;
            # only a repeated delivery of one would be kept at its arrival)
            self.assertGreater(sum(stamp == t for stamp, t in odom), 0.9 * len(odom))
            # the plan in force is republished with its first stamp: kept at its arrival
            self.assertGreater(bag.get_message_count(topic_filters=["/plan"]), 0.5 * WINDOW_S)
            last_status = list(bag.read_messages(topics=["/mission/status"]))[-1].message
            self.assertEqual(last_status.state, last_status.TIMED_OUT)
        self.assertEqual(yaml.safe_load(info.stdout)["messages"], sum(manifest["bag"]["messages"].values()))

        # the mapper's OctoMap, the projected map
        with open(os.path.join(bundle, ev.OCTOMAP), "rb") as f:
            self.assertTrue(f.read(64).startswith(b"# Octomap OcTree binary file"))
        self.assertIn("octomap.bt", manifest["octomap"])
        with open(os.path.join(bundle, ev.MAP_PNG), "rb") as f:
            w, h, rows = png_size_and_pixels(f.read())
        self.assertEqual((w, h), (manifest["projected_map"]["width"], manifest["projected_map"]["height"]))
        pixels = b"".join(rows)
        self.assertGreater(pixels.count(254), 1000)  # free space seen in 15 s
        self.assertGreater(pixels.count(0), 50)  # walls

        # the parameters and scenario of that mission, the WARN+ lines of its nodes
        with open(os.path.join(bundle, ev.PARAMS)) as f:
            params = yaml.safe_load(f)
        self.assertEqual(params["supervisor"]["budget_s"], BUDGET_S)
        self.assertEqual(params["supervisor"]["method"], "sa")
        self.assertEqual(params["planner"]["scorer"], "go2_frontier/SituationAwareScorer")
        self.assertIn("required_consumers", params["sim"]["lockstep"])
        with open(os.path.join(bundle, ev.SCENARIO), "rb") as a, open(S1, "rb") as b:
            self.assertEqual(a.read(), b.read())
        with open(os.path.join(bundle, ev.WARNINGS)) as f:
            warnings = f.read()
        self.assertIn("WARN /warn_probe", warnings)
        self.assertNotIn(" INFO ", warnings)

    def test_completed_trial_leaves_no_bundle(self):
        r = self.completed.result()
        self.assertEqual(r["outcome"], "COMPLETED", r["reason"])
        self.assertNotIn("bundle", r)
        self.assertFalse(os.path.exists(os.path.join(self.completed.dir, "bundle")))
        self.assertFalse(os.path.exists(os.path.join(self.completed.dir, "bundle.tmp")))

    def test_replay_reproduces_the_trial(self):
        rc, out, err, out_dir = self.replay_out["same"]
        self.assertEqual(rc, 0, out + err)
        self.assertIn("replay: IDENTICAL", out)
        self.assertNotIn("warning", err)
        # the replay (default window) keeps all of this 15 s trial in its own bundle's bag
        import rosbag
        with rosbag.Bag(os.path.join(out_dir, "bundle", ev.BAG)) as bag:
            self.assertLess(bag.get_start_time(), 1.0)
            self.assertAlmostEqual(bag.get_end_time(), BUDGET_S, delta=1e-6)

    def test_replay_of_another_code_version_warns_naming_both(self):
        rc, out, err, out_dir = self.replay_out["other_version"]
        self.assertEqual(rc, 0, out + err)
        with open(os.path.join(out_dir, "result.json")) as f:
            now = json.load(f)["version"]
        warning = [ln for ln in err.splitlines() if "warning" in ln]
        self.assertEqual(len(warning), 1, err)
        self.assertIn("0000000-other", warning[0])
        self.assertIn(now, warning[0])
        self.assertIn("replay: IDENTICAL", out)

    def test_tampered_result_fails_naming_the_field(self):
        rc, out, err, _ = self.replay_out["tampered"]
        self.assertEqual(rc, rp.EXIT_DIFFERENT, out + err)
        self.assertIn("replay: DIFFERENT: 1 field", out)
        self.assertIn("path_length_m: recorded %r" % (self.failed_result["path_length_m"] + 1.0), out)


if __name__ == "__main__":
    unittest.main()
