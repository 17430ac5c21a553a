"""One trial as a child process: command, private ROS environment, wall-clock limit, retry.

Outcome classes (kept apart in every report):
  done       a valid result of this trial exists (whatever the mission outcome was);
  bad_input  the runner exited 2 (its one-line reason is kept); not retried;
  infra      a hang (killed at the wall-clock limit), a crash, or exit 0 without a valid
             result; retried once, then reported as an infrastructure failure;
  interrupted  the evaluation was stopped (Ctrl-C / SIGTERM) while the trial ran.
Each trial owns OUT/trials/<id>/ (result.json, runner.log, attempts.json, ros_home/).
"""
import json
import os
import shutil
import signal
import socket
import subprocess
import threading
import time
from dataclasses import asdict, dataclass, field
from typing import List, Optional

from . import results

EXIT_BAD_INPUT = 2
RESULT_GRACE_S = 30.0  # ros runner: a launch still up this long after its result is complete is stopped
KILL_GRACE_S = 5.0  # SIGTERM -> SIGKILL


@dataclass
class Attempt:
    kind: str  # ok | bad_input | infra | interrupted
    reason: str
    exit_code: Optional[int]
    wall_s: float
    started: str


@dataclass
class TrialOutcome:
    trial_id: str
    status: str  # done | skipped | bad_input | infra | interrupted
    reason: str = ""
    attempts: List[Attempt] = field(default_factory=list)
    result: Optional[dict] = None

    @property
    def infra_failures(self):
        return sum(1 for a in self.attempts if a.kind == "infra")


def free_port():
    """A TCP port free right now on localhost (for a trial's own ROS master)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def trial_dir(out_dir, trial):
    return os.path.join(out_dir, "trials", trial.trial_id)


def result_path(out_dir, trial):
    return os.path.join(trial_dir(out_dir, trial), results.RESULT_NAME)


def existing_result(out_dir, trial, version=None):
    """(doc, None) for a complete valid result of this trial, else (None, reason). With a
    `version`, a result another code version wrote is stale: (None, "stale: ...")."""
    try:
        doc = results.load_for_trial(result_path(out_dir, trial), trial)
    except results.InvalidResult as e:
        return None, str(e)
    if is_stale(doc, version):
        return None, "stale: written by code version %s, the runner is %s" % (results.code_version(doc), version)
    return doc, None


def is_stale(doc, version):
    """Whether a valid result was written by another code version than `version` (None: any)."""
    return version is not None and results.code_version(doc) != version


def runner_version(runner, runner_exe):
    """The code version the runner's results will record (mission_runner --version; for
    roslaunch, git describe of the source tree, as the supervisor node records), or None when
    it cannot be told (then results of any version are reused)."""
    if runner == "ros":
        from .replay import current_code_version
        v = current_code_version()
        return v if v != "unknown" else None
    try:
        out = subprocess.run([runner_exe, "--version"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return None
    v = out.stdout.strip()
    return v if out.returncode == 0 and v and "\n" not in v else None


def read_attempts(out_dir, trial):
    p = os.path.join(trial_dir(out_dir, trial), "attempts.json")
    try:
        with open(p) as f:
            return [Attempt(**a) for a in json.load(f)]
    except (OSError, ValueError, TypeError):
        return []


def resolve_runner(runner, runner_exe=None):
    """Checks, before any trial starts, that the runner exists; returns the executable to
    call (None for roslaunch, which resolves mission.launch itself). ValueError says what is
    missing."""
    if runner_exe:
        path = shutil.which(runner_exe) or (runner_exe if os.access(runner_exe, os.X_OK) else None)
        if not path:
            raise ValueError("--runner-exe %s: not an executable" % runner_exe)
        return os.path.abspath(path)
    if runner == "ros":
        if shutil.which("roslaunch") is None:
            raise ValueError("--runner ros: roslaunch not found (source devel/setup.bash)")
        return None
    try:
        found = subprocess.run(["catkin_find", "--libexec", "go2_rescue", "mission_runner"], capture_output=True,
                               text=True, timeout=60).stdout.split()
    except (OSError, subprocess.SubprocessError) as e:
        raise ValueError("cannot look for mission_runner (catkin_find: %s); source devel/setup.bash" % e)
    exe = [p for p in found if os.access(p, os.X_OK)]
    if not exe:
        raise ValueError("mission_runner not found (catkin_find --libexec go2_rescue mission_runner: nothing): "
                         "build it (make build) or pass --runner-exe")
    return exe[0]


class TrialExecutor:
    """Runs trials as child processes in their own sessions, so a kill reaches every node."""

    def __init__(self, runner="inprocess", runner_exe=None, timeout_s=1800.0, retries=1,
                 budget_s=None, env=None):
        if runner not in ("inprocess", "ros"):
            raise ValueError("--runner must be inprocess or ros (got %s)" % runner)
        if timeout_s <= 0:
            raise ValueError("--trial-timeout-s must be > 0 (got %s)" % timeout_s)
        if retries < 0:
            raise ValueError("--retries must be >= 0 (got %s)" % retries)
        if budget_s is not None and not budget_s > 0:
            raise ValueError("--budget-s must be > 0 (got %s)" % budget_s)
        self.runner = runner
        self.runner_exe = runner_exe
        self.result_grace_s = RESULT_GRACE_S
        self.timeout_s = float(timeout_s)
        self.retries = retries
        self.budget_s = budget_s
        self.base_env = dict(os.environ if env is None else env)
        self._lock = threading.Lock()
        self._live = set()
        self.stop = threading.Event()

    # -- commands -----------------------------------------------------------------------
    def command(self, trial, tdir):
        """(argv, env) of one attempt; the environment gives the trial its own ROS_HOME,
        log folder and (ros runner) master port."""
        env = dict(self.base_env)
        env["ROS_HOME"] = os.path.join(tdir, "ros_home")
        env["ROS_LOG_DIR"] = os.path.join(tdir, "ros_home", "log")
        out = os.path.join(tdir, results.RESULT_NAME)
        if self.runner == "inprocess":
            exe = [self.runner_exe] if self.runner_exe else ["rosrun", "go2_rescue", "mission_runner"]  # resolved in cli
            argv = exe + ["--scenario", trial.scenario.path, "--method", trial.method,
                          "--seed", str(trial.seed), "--spawn-seed", str(trial.spawn_seed), "--out", out]
            if self.budget_s is not None:
                argv += ["--budget-s", repr(float(self.budget_s))]
            for k, v in trial.overrides:
                argv += ["--set", "%s=%s" % (k, v)]
        else:
            if trial.overrides:
                raise ValueError("--set/--ablate need --runner inprocess (mission.launch takes no overrides)")
            port = free_port()
            env["ROS_MASTER_URI"] = "http://localhost:%d" % port
            exe = [self.runner_exe] if self.runner_exe else ["roslaunch"]
            argv = exe + ["-p", str(port), "go2_rescue", "mission.launch",
                          "scenario:=%s" % trial.scenario.path, "method:=%s" % trial.method,
                          "seed:=%d" % trial.seed, "spawn_seed:=%d" % trial.spawn_seed,
                          "output_dir:=%s" % tdir, "headless:=true", "lockstep:=true", "rtf:=0"]
            if self.budget_s is not None:
                argv.append("budget_s:=%s" % repr(float(self.budget_s)))
        return argv, env

    # -- process handling ---------------------------------------------------------------
    def _register(self, proc, add):
        with self._lock:
            (self._live.add if add else self._live.discard)(proc)

    @staticmethod
    def _kill_group(proc, grace_s=KILL_GRACE_S):
        """SIGTERM the child's whole process group, SIGKILL after grace_s."""
        for sig, wait_s in ((signal.SIGTERM, grace_s), (signal.SIGKILL, 5.0)):
            try:
                os.killpg(proc.pid, sig)
            except (ProcessLookupError, PermissionError):
                pass
            deadline = time.monotonic() + wait_s
            while time.monotonic() < deadline:
                if proc.poll() is not None and not _group_alive(proc.pid):
                    return
                time.sleep(0.05)
        proc.poll()

    def kill_all(self):
        """Stops every running trial (Ctrl-C); their results stay absent, so a rerun redoes them."""
        self.stop.set()
        with self._lock:
            live = list(self._live)
        threads = [threading.Thread(target=self._kill_group, args=(p, 2.0)) for p in live]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    def _attempt(self, trial, tdir):
        for stale in (os.path.join(tdir, results.RESULT_NAME), os.path.join(tdir, results.BUNDLE_NAME)):
            if os.path.isdir(stale):
                shutil.rmtree(stale)
            elif os.path.exists(stale):
                os.remove(stale)
        os.makedirs(os.path.join(tdir, "ros_home", "log"), exist_ok=True)
        started = time.strftime("%Y-%m-%dT%H:%M:%S")
        t0 = time.monotonic()
        try:
            argv, env = self.command(trial, tdir)
        except ValueError as e:
            return Attempt("bad_input", str(e), None, 0.0, started)
        log_path = os.path.join(tdir, "runner.log")
        err_path = os.path.join(tdir, "runner.stderr.log")
        with open(log_path, "a") as log, open(err_path, "w") as err:
            log.write("# %s %s\n" % (started, " ".join(argv)))
            log.flush()
            try:
                proc = subprocess.Popen(argv, stdout=log, stderr=err, stdin=subprocess.DEVNULL,
                                        env=env, cwd=tdir, start_new_session=True)
            except OSError as e:
                return Attempt("infra", "cannot start %s: %s" % (argv[0], e), None, 0.0, started)
            self._register(proc, True)
            try:
                kind, reason = self._wait(proc, trial, tdir, t0)
            finally:
                self._kill_group(proc)  # nodes left behind by a runner that exited
                self._register(proc, False)
        wall = time.monotonic() - t0
        with open(err_path, errors="replace") as f:
            err_text = f.read()
        with open(log_path, "a") as log:
            log.write(err_text)
        rc = proc.returncode
        if kind is None:  # the process ended by itself
            if rc == 0:
                doc, why = existing_result(os.path.dirname(os.path.dirname(tdir)), trial)
                kind, reason = ("ok", "") if doc is not None else ("infra", "exit 0 but " + why)
            elif rc == EXIT_BAD_INPUT:
                kind, reason = "bad_input", _last_line(err_text) or "exit 2 (no reason given)"
            else:
                what = "killed by signal %d" % -rc if rc < 0 else "exit code %d" % rc
                last = _last_line(err_text)
                kind, reason = "infra", what + (": " + last if last else "")
        return Attempt(kind, reason, rc, round(wall, 3), started)

    def _wait(self, proc, trial, tdir, t0):
        """Waits for the child; (None, '') when it ended by itself, else (kind, reason)."""
        out_dir = os.path.dirname(os.path.dirname(tdir))
        seen_result_at = None
        while True:
            try:
                proc.wait(timeout=0.2)
                return None, ""
            except subprocess.TimeoutExpired:
                pass
            if self.stop.is_set():
                return "interrupted", "evaluation interrupted"
            now = time.monotonic()
            if now - t0 > self.timeout_s:
                return "infra", "wall-clock limit %.0f s exceeded (killed)" % self.timeout_s
            if self.runner == "ros":
                if seen_result_at is None:
                    if existing_result(out_dir, trial)[0] is not None:
                        seen_result_at = now
                elif now - seen_result_at > self.result_grace_s:
                    return "ok", "launch stopped %.0f s after its complete result" % self.result_grace_s

    def run(self, trial, out_dir):
        """Runs a trial (one retry for infrastructure failures); appends to attempts.json."""
        tdir = trial_dir(out_dir, trial)
        os.makedirs(tdir, exist_ok=True)
        history = read_attempts(out_dir, trial)
        outcome = TrialOutcome(trial.trial_id, "infra")
        for _ in range(1 + self.retries):
            if self.stop.is_set():
                outcome.status, outcome.reason = "interrupted", "evaluation interrupted"
                break
            a = self._attempt(trial, tdir)
            outcome.attempts.append(a)
            if a.kind == "ok":
                outcome.status, outcome.reason = "done", ""
                outcome.result = existing_result(out_dir, trial)[0]
                break
            outcome.status, outcome.reason = a.kind, a.reason
            if a.kind != "infra":
                break
        with open(os.path.join(tdir, "attempts.json"), "w") as f:
            json.dump([asdict(a) for a in history + outcome.attempts], f, indent=1)
        return outcome


def _last_line(text):
    lines = [ln.strip() for ln in text.strip().splitlines() if ln.strip()]
    return lines[-1][:300] if lines else ""


def _group_alive(pgid):
    try:
        os.killpg(pgid, 0)
        return True
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
