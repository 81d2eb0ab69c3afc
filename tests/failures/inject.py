#!/usr/bin/env python3
"""Failure injection: a job that meets a failure -- an output it cannot write, a full disk, a
file-size limit, input files that only some ranks can see, a rank out of memory -- must END
(never hang) with the exit code of the contract, within a bound, with one message; outputs
written before the failure stay whole; and only rank 0 reads inputs and writes outputs, so a
job whose ranks run in folders of their own behaves as if they shared rank 0's.

Exit codes of hooke (src/app/hooke.cpp): 0 ok, 1 bad input, 2 a step did not converge, 3
internal error (out of memory included), 4 an output could not be written during the run.

Cases (--case; README.md in this folder says what each injects and asserts):
  frame-unwritable      a directory where frame 4 goes: its rename fails -> exit 4
  files-on-rank0-only   MPMD, each rank its own working folder, the inputs only in rank 0's
                        -> exit 0, positions as a 1-rank run's, other folders untouched
  files-on-rank1-only   the mirror: rank 0's folder lacks one input (each in turn) -> exit 1,
                        the message names it
  full-disk             the output folder a 256 KiB tmpfs -> exit 4, what is left parses
                        (skipped, exit 77, where tmpfs cannot be mounted)
  file-size-limit       rank 0 under RLIMIT_FSIZE 64 KiB, SIGXFSZ ignored (EFBIG) -> exit 4
  rank1-out-of-memory   rank 1 alone under RLIMIT_AS -> exit 3 (skipped, exit 77, where MPI
                        cannot even start a small job under the limit)

Every job runs in a session of its own; one that outlives its hang timeout is killed, every
process of its session, and reported as hung. The harness exits 0 when the case passes, 77
when the environment cannot host it, and non-zero with a FAILED message otherwise.
"""
import argparse
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "tests", "tools"))
from check_signal import read_checkpoint  # noqa: E402  (tests/tools is not a package)
from hooke_tools import read_triples  # noqa: E402

SKIP = 77  # ctest's SKIP_RETURN_CODE for these tests
WHEEL = os.path.join(REPO, "examples", "04-ibamr-wheel")
SOLVER = os.path.join(REPO, "xml-params", "linear-solver", "cg-sgs.xml")
# One error message a job: the first line of what hooke says of a failure.
ERROR_LINE = re.compile(r"^hooke: (error|step failed|output failed|internal error|out of memory)"
                        r".*$", re.M)
# Runs the rest of its arguments under a resource limit; SIGXFSZ ignored, so that writing past
# RLIMIT_FSIZE fails with EFBIG instead of killing the process (exact bytes: dash's `ulimit -f`
# counts 512-byte blocks, bash's 1024-byte ones).
LIMIT_WRAPPER = ("import os, resource, signal, sys; "
                 "signal.signal(signal.SIGXFSZ, signal.SIG_IGN); n = int(sys.argv[2]); "
                 "resource.setrlimit(getattr(resource, sys.argv[1]), (n, n)); "
                 "os.execv(sys.argv[3], sys.argv[3:])")
QUIET = ["--set", "Output/Progress Every=-1"]


class Skip(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Jobs: run in a session of their own, never left running.

def session_processes(sid):
    """(pid, command line) of the live processes of session `sid`."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                stat = f.read()
            fields = stat[stat.rindex(")") + 2:].split()
            if fields[0] == "Z" or int(fields[3]) != sid:
                continue
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                cmdline = f.read().replace(b"\0", b" ").decode(errors="replace").strip()
        except (OSError, ValueError, IndexError):
            continue
        found.append((int(entry), cmdline))
    return found


def kill_session(sid):
    """SIGKILLs every process of session `sid` (the job's mpiexec, its ranks, its wrappers) by
    pid, until none is left."""
    for _ in range(50):
        procs = session_processes(sid)
        if not procs:
            return
        for pid, _ in procs:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        time.sleep(0.1)


class Result:
    def __init__(self, argv, code, seconds, output, strays, hung_procs):
        self.argv, self.code, self.seconds, self.output = argv, code, seconds, output
        self.strays, self.hung_procs = strays, hung_procs

    @property
    def hung(self):
        return self.code is None

    def describe(self):
        what = (f"HUNG: killed after {self.seconds:.1f} s" if self.hung
                else f"exit {self.code} after {self.seconds:.1f} s")
        lines = [f"$ {' '.join(quote(a) for a in self.argv)}", what]
        if self.hung_procs:
            lines.append("processes still running when killed:")
            lines += [f"  {pid} {cmd[:200]}" for pid, cmd in self.hung_procs]
        if self.strays:
            lines.append("processes left running after the job ended (killed):")
            lines += [f"  {pid} {cmd[:200]}" for pid, cmd in self.strays]
        tail = self.output.strip().splitlines()[-40:]
        if tail:
            lines.append("output (last 40 lines):")
            lines += ["  " + line for line in tail]
        return "\n".join(lines)


def quote(word):
    return word if re.fullmatch(r"[\w@%+=:,./-]+", word) else "'" + word.replace("'", "'\\''") + "'"


def run_job(argv, env, hang_timeout, cwd=None):
    """Runs argv in a new session, its output in a file (a pipe nobody reads could block it)."""
    with tempfile.TemporaryFile(mode="w+", prefix="hooke-inject-log-") as log:
        start = time.monotonic()
        proc = subprocess.Popen(argv, cwd=cwd, env=env, stdin=subprocess.DEVNULL, stdout=log,
                                stderr=subprocess.STDOUT, start_new_session=True)
        hung_procs, strays = [], []
        try:
            proc.wait(timeout=hang_timeout)
            code = proc.returncode
            seconds = time.monotonic() - start
            # mpiexec is gone; its ranks must be too (allow them a moment to be reaped).
            deadline = time.monotonic() + 3
            while session_processes(proc.pid) and time.monotonic() < deadline:
                time.sleep(0.1)
            strays = session_processes(proc.pid)
        except subprocess.TimeoutExpired:
            code, seconds = None, time.monotonic() - start
            hung_procs = session_processes(proc.pid)
        finally:
            kill_session(proc.pid)
            if proc.poll() is None:
                proc.kill()
            proc.wait()
        log.seek(0)
        output = log.read()
    return Result(argv, code, seconds, output, strays, hung_procs)


class Harness:
    def __init__(self, args):
        self.args = args
        self.env = dict(os.environ)
        if os.geteuid() == 0:  # Open MPI refuses root unless told (tests/CMakeLists.txt does too)
            self.env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
            self.env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        self.failures = []
        self.notes = []

    def mpiexec(self, contexts, mca=()):
        """An mpiexec command line; `contexts` a list of (wdir or None, wrapper words, hooke
        arguments), one rank each; consecutive identical contexts are merged."""
        argv = [self.args.mpiexec, "--oversubscribe", *mca]
        merged = []
        for context in contexts:
            if merged and merged[-1][1] == context:
                merged[-1][0] += 1
            else:
                merged.append([1, context])
        for i, (count, (wdir, wrapper, words)) in enumerate(merged):
            if i:
                argv.append(":")
            argv += ["-np", str(count)]
            if wdir:
                argv += ["-wdir", wdir]
            argv += list(wrapper) + [self.args.hooke] + list(words)
        return argv

    def run(self, argv, limit, cwd=None):
        hang = self.args.hang_timeout or max(60.0, 3 * limit)
        return run_job(argv, self.env, hang, cwd)

    def fail(self, label, text, result=None):
        self.failures.append(f"{label}: {text}" + (f"\n{result.describe()}" if result else ""))

    def expect(self, label, result, code, limit, message=None):
        """Exit code, wall time, no process left behind, and (for a failure) one error message
        that contains every text of `message`."""
        ok = True
        if result.hung:
            self.fail(label, f"the job hung (expected exit {code} within {limit:.0f} s)", result)
            return False
        if result.code != code:
            self.fail(label, f"exit {result.code}, expected {code}", result)
            ok = False
        if result.seconds > limit:
            self.fail(label, f"took {result.seconds:.1f} s, the bound is {limit:.0f} s", result)
            ok = False
        if result.strays:
            self.fail(label, "ranks were left running after mpiexec ended", result)
            ok = False
        errors = [m.group(0) for m in ERROR_LINE.finditer(result.output)]
        if code == 0:
            if errors:
                self.fail(label, f"error message(s) from a successful run: {errors}", result)
                ok = False
        else:
            if len(errors) != 1:
                self.fail(label, f"{len(errors)} error messages, expected one: {errors}", result)
                ok = False
            for text in message or ():
                if not any(text in e for e in errors):
                    self.fail(label, f"the error message does not contain {text!r}", result)
                    ok = False
        print(f"{label}: exit {result.code} in {result.seconds:.1f} s"
              + (f" -- {errors[0][:300]}" if errors else ""))
        return ok


def ranks_contexts(ranks, first, rest):
    """rank 0 as `first`, ranks 1.. as `rest(rank)`."""
    return [first] + [rest(r) for r in range(1, ranks)]


# ---------------------------------------------------------------------------------------------
# What a failed run may leave: every file whole.

def check_folder(folder, nodes=None):
    """Problems with the files in `folder` (recursively): each must parse as what it is."""
    problems = []
    for root, dirs, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, folder)
            try:
                problem = check_file(path, name, nodes)
            except Exception as e:  # a parser's own error is the finding
                problem = f"{type(e).__name__}: {e}"
            if problem:
                problems.append(f"{rel} ({os.path.getsize(path)} bytes): {problem}")
    return problems


def check_file(path, name, nodes):
    if ".tmp" in name:
        return "a temporary file left behind"
    if name.endswith((".vtu", ".pvd")):
        root = ET.parse(path).getroot()
        if root.tag != "VTKFile":
            return f"root element <{root.tag}>, not <VTKFile>"
        if name.endswith(".vtu") and nodes is not None:
            piece = root.find("./UnstructuredGrid/Piece")
            if piece is None or int(piece.get("NumberOfPoints", -1)) != nodes:
                return f"not a piece of {nodes} points"
        return None
    if name.endswith(".json"):
        with open(path) as f:
            json.load(f)
        return None
    if name.endswith(".jsonl"):
        with open(path) as f:
            text = f.read()
        if text and not text.endswith("\n"):
            return "its last line is cut"
        for n, line in enumerate(text.splitlines(), 1):
            try:
                json.loads(line)
            except ValueError as e:
                return f"line {n}: {e}"
        return None
    if name.endswith(".txt"):
        rows = read_triples(path, skip_blank=False)  # a blank line is a malformed file
        if nodes is not None and len(rows) != nodes:
            return f"{len(rows)} lines, {nodes} nodes"
        if any(len(r) != 3 or not all(math.isfinite(v) for v in r) for r in rows):
            return "a line is not three finite numbers"
        return None
    if name.endswith(".vertex"):  # the final positions, after a count line
        with open(path) as f:
            lines = f.read().splitlines()
        count = int(lines[0]) if lines and lines[0].strip().isdigit() else -1
        if count != len(lines) - 1 or (nodes is not None and count != nodes):
            return f"count line {lines[:1]}, {len(lines) - 1} lines, {nodes} nodes"
        return None
    if name.endswith(".hkp"):
        read_checkpoint(path)  # raises ValueError if truncated or corrupt
        return None
    return "a file this harness does not know how to check (add it to check_file)"


def series(folder, name="hooke"):
    """The frames the .pvd lists; raises if it does not parse."""
    root = ET.parse(os.path.join(folder, f"{name}.pvd")).getroot()
    return [d.get("file") for d in root.iter("DataSet")]


def frame(step, name="hooke"):
    return f"{name}_{step:06d}.vtu"


# ---------------------------------------------------------------------------------------------
# Scenes.

def lattice_scene(path, n, steps, vtk_every):
    """A jittered n x n x n lattice of springs (n^3 nodes), the default scene's kind."""
    text = f"""<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Lattice"/>
      <Parameter name="Nodes X" type="int" value="{n}"/>
      <Parameter name="Nodes Y" type="int" value="{n}"/>
      <Parameter name="Nodes Z" type="int" value="{n}"/>
      <Parameter name="Spacing" type="double" value="0.1"/>
      <Parameter name="Stiffness" type="double" value="200"/>
      <Parameter name="Diagonal Stiffness" type="double" value="100"/>
      <Parameter name="Position Jitter" type="double" value="0.1"/>
      <Parameter name="Seed" type="int" value="7"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.005"/>
    <Parameter name="Number of Steps" type="int" value="{steps}"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="{vtk_every}"/>
    <Parameter name="Progress Every" type="int" value="-1"/>
  </ParameterList>
</ParameterList>
"""
    with open(path, "w") as f:
        f.write(text)
    return path


def data_rows(path):
    """IBAMR-format records: '#' comments and blank lines skipped, the count line dropped."""
    rows = []
    with open(path) as f:
        for line in f:
            words = line.split("#", 1)[0].split()
            if words:
                rows.append(words)
    return rows[1:]


# Every input of the file scene, and what the message must name when rank 0 lacks it.
WHEEL_FILES = ["scene.xml", "wheel.vertex", "wheel.spring", "wheel.mass", "wheel.velocity",
               "wheel.anchor", "wheel.loads", "wheel.target", "wheel.target-positions",
               "wheel.damping", "solver.xml", "start.hkp"]
WHEEL_STEPS, WHEEL_RESTART_STEP = 20, 10


def wheel_inputs(folder):
    """examples/04-ibamr-wheel's files plus a mass, a velocity, a target-positions and a
    per-link damping file, so that every file key of a scene is read; a linear-solver file.
    The checkpoint (start.hkp) is added by files_setup."""
    os.makedirs(folder, exist_ok=True)
    for name in ("wheel.vertex", "wheel.spring", "wheel.anchor", "wheel.loads", "wheel.target"):
        shutil.copy(os.path.join(WHEEL, name), folder)
    shutil.copy(SOLVER, os.path.join(folder, "solver.xml"))
    vertices = [[float(v) for v in r[:3]] for r in data_rows(os.path.join(WHEEL, "wheel.vertex"))]
    links = len(data_rows(os.path.join(WHEEL, "wheel.spring")))
    targets = [int(r[0]) for r in data_rows(os.path.join(WHEEL, "wheel.target"))]
    n = len(vertices)

    def write(name, rows):
        with open(os.path.join(folder, name), "w") as f:
            f.write(f"{len(rows)}\n" + "".join(" ".join(repr(v) for v in r) + "\n" for r in rows))

    write("wheel.mass", [[0.01 * (1 + 0.03 * (i % 7))] for i in range(n)])
    write("wheel.velocity", [[0.0, 0.0, 0.05 * math.sin(i)] for i in range(n)])
    write("wheel.target-positions", [[x, y, z + 0.01] for x, y, z in
                                     (vertices[i] for i in targets)])
    write("wheel.damping", [[0.001 * (1 + i % 3)] for i in range(links)])
    with open(os.path.join(folder, "scene.xml"), "w") as f:
        f.write(f"""<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="wheel.vertex"/>
    <Parameter name="Spring File" type="string" value="wheel.spring"/>
    <Parameter name="Mass File" type="string" value="wheel.mass"/>
    <Parameter name="Velocity File" type="string" value="wheel.velocity"/>
    <ParameterList name="Effects">
      <ParameterList name="Target Points">
        <Parameter name="File" type="string" value="wheel.target"/>
        <Parameter name="Target Positions File" type="string" value="wheel.target-positions"/>
      </ParameterList>
      <ParameterList name="Pinned Nodes">
        <Parameter name="File" type="string" value="wheel.anchor"/>
      </ParameterList>
      <ParameterList name="Point Loads">
        <Parameter name="File" type="string" value="wheel.loads"/>
        <Parameter name="Ramp Time" type="double" value="0.05"/>
      </ParameterList>
      <ParameterList name="Dashpots">
        <Parameter name="File" type="string" value="wheel.damping"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.005"/>
    <Parameter name="Number of Steps" type="int" value="{WHEEL_STEPS}"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="5"/>
    <Parameter name="Progress Every" type="int" value="-1"/>
  </ParameterList>
</ParameterList>
""")
    return n


# Relative paths: each rank resolves them in its own working folder, the scene's files in the
# scene's folder.
WHEEL_ARGS = ["scene.xml", "--linear-solver", "solver.xml", "--restart", "start.hkp"]


def listing(folder):
    return sorted(os.path.relpath(os.path.join(r, n), folder)
                  for r, ds, fs in os.walk(folder) for n in ds + fs)


# ---------------------------------------------------------------------------------------------
# The cases.

def case_frame_unwritable(h, tmp):
    ranks, limit = h.args.ranks, h.limit(20)
    scene = lattice_scene(os.path.join(tmp, "scene.xml"), 6, 10, 1)
    out = os.path.join(tmp, "out")
    # Root ignores permissions; a directory in the way of the rename stops it for anyone.
    os.makedirs(os.path.join(out, frame(4)))
    argv = h.mpiexec([(None, [], [scene, "--output-dir", out])] * ranks)
    r = h.run(argv, limit)
    h.expect(f"frame-unwritable on {ranks} rank(s)", r, 4, limit, message=[frame(4)])
    if r.hung:
        return
    problems = check_folder(out, nodes=216)
    if problems:
        h.fail("frame-unwritable", "files left broken:\n  " + "\n  ".join(problems))
    if not os.path.isdir(os.path.join(out, frame(4))):
        h.fail("frame-unwritable", f"the directory {frame(4)} is gone")
    try:
        listed = series(out)
    except (OSError, ET.ParseError) as e:
        h.fail("frame-unwritable", f"hooke.pvd does not parse: {e}")
        return
    earlier = [frame(s) for s in range(4)]
    missing = [f for f in earlier if f not in listed or not os.path.isfile(os.path.join(out, f))]
    if missing:
        h.fail("frame-unwritable", f"frames written before the failure are gone or unlisted: "
                                   f"{missing} (hooke.pvd lists {listed})")
    bad = [f for f in listed if not os.path.isfile(os.path.join(out, f))]
    if bad:
        h.fail("frame-unwritable", f"hooke.pvd lists frames that are not files: {bad}")
    h.notes.append(f"hooke.pvd lists {len(listed)} frame(s); left: {sorted(os.listdir(out))}")


def files_setup(h, tmp):
    """prep/: the inputs and a 1-rank run to WHEEL_RESTART_STEP that writes start.hkp; ref/: the
    1-rank run from it to the end, the answer the multi-rank jobs must give."""
    prep = os.path.join(tmp, "prep")
    nodes = wheel_inputs(prep)
    limit = h.limit(30)
    first = ["scene.xml", "--linear-solver", "solver.xml",
             "--set", f"Time Integration/Number of Steps={WHEEL_RESTART_STEP}",
             "--set", f"Checkpoint/Every={WHEEL_RESTART_STEP}", "--output-dir", "first"]
    r = h.run(h.mpiexec([(prep, [], first)]), limit)
    checkpoint = os.path.join(prep, "first", "checkpoint.hkp")
    if r.code != 0 or not os.path.isfile(checkpoint):
        sys.exit("FAILED: the run that writes the checkpoint the case restarts from:\n"
                 + r.describe())
    shutil.copy(checkpoint, os.path.join(prep, "start.hkp"))
    shutil.rmtree(os.path.join(prep, "first"))
    ref = os.path.join(tmp, "ref")
    shutil.copytree(prep, ref)
    r = h.run(h.mpiexec([(ref, [], WHEEL_ARGS)]), limit)
    if r.code != 0:
        sys.exit(f"FAILED: the 1-rank reference run:\n{r.describe()}")
    return prep, nodes, read_triples(os.path.join(ref, "hooke-output", "positions.txt"))


def rank_folders(tmp, name, ranks):
    folders = [os.path.join(tmp, f"{name}-rank{r}") for r in range(ranks)]
    for f in folders:
        os.makedirs(f)
    return folders


def case_files_on_rank0_only(h, tmp):
    ranks, limit = h.args.ranks, h.limit(30)
    prep, nodes, expected = files_setup(h, tmp)
    folders = rank_folders(tmp, "job", ranks)
    shutil.rmtree(folders[0])
    shutil.copytree(prep, folders[0])
    argv = h.mpiexec([(folder, [], WHEEL_ARGS) for folder in folders])
    r = h.run(argv, limit)
    label = f"files-on-rank0-only on {ranks} ranks"
    if not h.expect(label, r, 0, limit):
        return
    for folder in folders[1:]:
        if listing(folder):
            h.fail(label, f"rank {folders.index(folder)} wrote into its folder: {listing(folder)}")
    out = os.path.join(folders[0], "hooke-output")
    got = read_triples(os.path.join(out, "positions.txt"))
    if len(got) != len(expected) or len(got) != nodes:
        h.fail(label, f"{len(got)} positions, the 1-rank run wrote {len(expected)}")
        return
    scale = max(abs(v) for row in expected for v in row)
    worst = max(abs(a - b) for ra, rb in zip(got, expected) for a, b in zip(ra, rb))
    if not worst <= h.args.rtol * scale:
        h.fail(label, f"positions differ from the 1-rank run by {worst / scale:.2e} relative "
                      f"(tolerance {h.args.rtol:.0e})")
    summary = json.load(open(os.path.join(out, "summary.json")))
    if summary.get("status") != "completed":
        h.fail(label, f"summary status {summary.get('status')!r}")
    h.notes.append(f"positions agree with the 1-rank run to {worst / scale:.1e} relative")


def case_files_on_rank1_only(h, tmp):
    ranks, limit = h.args.ranks, h.limit(15)
    prep, _, _ = files_setup(h, tmp)
    for missing in WHEEL_FILES:
        tag = missing.replace(".", "-")
        folders = rank_folders(tmp, tag, ranks)
        for folder in folders[1:]:
            shutil.rmtree(folder)
            shutil.copytree(prep, folder)
        if missing != "scene.xml":  # rank 0 has every input but this one
            shutil.rmtree(folders[0])
            shutil.copytree(prep, folders[0])
            os.remove(os.path.join(folders[0], missing))
        before = [listing(f) for f in folders[1:]]
        argv = h.mpiexec([(folder, [], WHEEL_ARGS) for folder in folders])
        r = h.run(argv, limit)
        label = f"files-on-rank1-only on {ranks} ranks, {missing} missing on rank 0"
        h.expect(label, r, 1, limit, message=[missing])
        if r.hung:  # the others would most likely hang too: a minute each
            rest = WHEEL_FILES[WHEEL_FILES.index(missing) + 1:]
            if rest:
                h.fail("files-on-rank1-only", f"not tried after the hang: {rest}")
            return
        if [listing(f) for f in folders[1:]] != before:
            h.fail(label, "a rank other than 0 wrote into its folder")


def case_full_disk(h, tmp):
    ranks, limit = h.args.ranks, h.limit(20)
    scene = lattice_scene(os.path.join(tmp, "scene.xml"), 6, 10, 1)
    disk = os.path.join(tmp, "disk")
    os.makedirs(disk)
    try:
        mount = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={h.args.disk_size}",
                                "tmpfs", disk], capture_output=True, text=True)
    except OSError as e:
        raise Skip(f"cannot run mount: {e}")
    if mount.returncode != 0:
        raise Skip(f"cannot mount a tmpfs: {(mount.stderr or mount.stdout).strip()}")
    try:
        out = os.path.join(disk, "out")
        words = [scene, "--output-dir", out, "--set", "Checkpoint/Every=2"]
        argv = h.mpiexec([(None, [], words)] * ranks)
        r = h.run(argv, limit)
        h.expect(f"full-disk on {ranks} rank(s)", r, 4, limit, message=[out])
        if r.hung:
            return
        problems = check_folder(out, nodes=216) if os.path.isdir(out) else []
        if problems:
            h.fail("full-disk", "files left broken:\n  " + "\n  ".join(problems))
        left = sorted(os.listdir(out)) if os.path.isdir(out) else []
        if "hooke.pvd" in left:
            try:
                listed = series(out)
                bad = [f for f in listed if not os.path.isfile(os.path.join(out, f))]
                if bad:
                    h.fail("full-disk", f"hooke.pvd lists frames that are not there: {bad}")
            except (OSError, ET.ParseError) as e:
                h.fail("full-disk", f"hooke.pvd does not parse: {e}")
        usage = shutil.disk_usage(disk)
        h.notes.append(f"left on the {h.args.disk_size} disk ({usage.used // 1024} KiB used): "
                       f"{left}")
    finally:
        # The job's processes are gone (run_job kills its whole session), so the disk is free.
        if subprocess.run(["umount", disk], capture_output=True).returncode != 0:
            subprocess.run(["umount", "-l", disk], capture_output=True)


def case_file_size_limit(h, tmp):
    """Two runs: frames bigger than the limit (frame 0 fails); then small frames and a steps
    file, appended step by step, that crosses the limit mid-run."""
    ranks = h.args.ranks
    wrapper = [sys.executable, "-c", LIMIT_WRAPPER, "RLIMIT_FSIZE", str(h.args.file_limit)]
    # Open MPI's shared-memory transport sizes its segment files with ftruncate, which the limit
    # refuses too (a warning, a degraded transport): the ranks talk TCP instead.
    mca = ["--mca", "btl", "self,tcp"] if ranks > 1 else []
    # (what, lattice side, steps, VTK Every, bound): 216 nodes and ~100 KiB frames; 64 nodes,
    # ~30 KiB frames and ~0.9 KiB of steps file a step, so the failure comes at about step 72
    # (its bound allows for the 72 steps: 3-11 s on 3 ranks over TCP on 2 cores).
    runs = [("frame 0 over the limit", 6, 10, 1, 20),
            ("steps file over the limit", 4, 100, 25, 30)]
    for what, n, steps, every, bound in runs:
        limit = h.limit(bound)
        name = f"n{n}"
        scene = lattice_scene(os.path.join(tmp, f"{name}.xml"), n, steps, every)
        out = os.path.join(tmp, f"out-{name}")
        words = [scene, "--output-dir", out, "--set", "Checkpoint/Every=2"]
        argv = h.mpiexec(ranks_contexts(ranks, (None, wrapper, words), lambda r: (None, [], words)),
                         mca)
        r = h.run(argv, limit)
        label = f"file-size-limit on {ranks} rank(s), {what}"
        h.expect(label, r, 4, limit, message=[out])
        if r.hung:
            continue
        left = sorted(os.listdir(out)) if os.path.isdir(out) else []
        problems = check_folder(out, nodes=n ** 3) if left else []
        big = [f for f in left if os.path.getsize(os.path.join(out, f)) > h.args.file_limit]
        if big:
            problems.append(f"files over the limit: {big}")
        if "hooke.pvd" in left:
            try:
                listed = series(out)
                bad = [f for f in listed if not os.path.isfile(os.path.join(out, f))]
                if bad:
                    problems.append(f"hooke.pvd lists frames that are not there: {bad}")
            except (OSError, ET.ParseError) as e:
                problems.append(f"hooke.pvd does not parse: {e}")
        if problems:
            h.fail(label, "files left broken:\n  " + "\n  ".join(problems))
        h.notes.append(f"{what}: left {left}")


def case_rank1_out_of_memory(h, tmp):
    ranks, limit = h.args.ranks, h.limit(30)
    limit_bytes = h.args.memory_limit_mb * 2**20
    # One malloc arena: glibc reserves 64 MiB of address space for each extra arena (whether
    # a thread gets one depends, it seems, on timing); without this the address space a small
    # job needs varies by more than the margins here (a 64-node job failed at 300 MiB 4 times
    # in 5 and passed at 250 and 350).
    wrapper = ["env", "MALLOC_ARENA_MAX=1", sys.executable, "-c", LIMIT_WRAPPER, "RLIMIT_AS",
               str(limit_bytes)]

    def job(scene):
        words = [scene, "--output-dir", os.path.join(tmp, "out-" + os.path.basename(scene)), *QUIET]
        return h.mpiexec([(None, [], words)] + [(None, wrapper if r == 1 else [], words)
                                                for r in range(1, ranks)])

    # The limit must let MPI start and a small job run; where it does not, the environment
    # cannot host the case (Open MPI itself then fails or hangs, which is not hooke's doing).
    small = lattice_scene(os.path.join(tmp, "small.xml"), 4, 1, 0)
    r = h.run(job(small), h.limit(30))
    if r.code != 0:
        raise Skip(f"a 64-node job does not run with rank 1 under RLIMIT_AS "
                   f"{h.args.memory_limit_mb} MiB, so this environment cannot host the case:\n"
                   f"{r.describe()}")
    # Generating this lattice alone needs several times the limit on rank 1 (every rank builds
    # its own copy of a generated network); rank 0 has no limit.
    big = lattice_scene(os.path.join(tmp, "big.xml"), h.args.oom_lattice, 1, 0)
    r = h.run(job(big), limit)
    h.expect(f"rank1-out-of-memory on {ranks} ranks ({h.args.oom_lattice}^3 nodes, rank 1 under "
             f"{h.args.memory_limit_mb} MiB)", r, 3, limit, message=["memory"])


CASES = {
    "frame-unwritable": (case_frame_unwritable, 1),
    "files-on-rank0-only": (case_files_on_rank0_only, 2),
    "files-on-rank1-only": (case_files_on_rank1_only, 2),
    "full-disk": (case_full_disk, 1),
    "file-size-limit": (case_file_size_limit, 1),
    "rank1-out-of-memory": (case_rank1_out_of_memory, 2),
}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--hooke", required=True)
    p.add_argument("--mpiexec", default="mpiexec")
    p.add_argument("--case", required=True, choices=CASES)
    p.add_argument("--ranks", type=int, default=2)
    p.add_argument("--time-limit", type=float, default=None,
                   help="seconds a job may take, launch to exit (default: the case's own)")
    p.add_argument("--hang-timeout", type=float, default=None,
                   help="seconds after which a job is killed as hung (default: 3 x the limit, "
                        "at least 60)")
    p.add_argument("--rtol", type=float, default=1e-10, help="files-on-rank0-only: positions")
    p.add_argument("--disk-size", default="256k", help="full-disk: the tmpfs's size")
    p.add_argument("--file-limit", type=int, default=64 * 1024, help="file-size-limit: bytes")
    p.add_argument("--memory-limit-mb", type=int, default=300,
                   help="rank1-out-of-memory: rank 1's RLIMIT_AS")
    p.add_argument("--oom-lattice", type=int, default=80,
                   help="rank1-out-of-memory: nodes along each side of the lattice")
    p.add_argument("--keep", action="store_true", help="keep the work folder, print its path")
    args = p.parse_args()
    run, min_ranks = CASES[args.case]
    if args.ranks < min_ranks:
        p.error(f"{args.case} needs at least {min_ranks} ranks")
    args.hooke = os.path.abspath(args.hooke)
    h = Harness(args)
    h.limit = lambda default: args.time_limit if args.time_limit is not None else default

    tmp = tempfile.mkdtemp(prefix=f"hooke-inject-{args.case}-")
    try:
        run(h, tmp)
    except Skip as e:
        print(f"SKIPPED ({args.case}, {args.ranks} rank(s)): {e}")
        sys.exit(SKIP)
    finally:
        if args.keep:
            print(f"work folder kept: {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    for note in h.notes:
        print(note)
    if h.failures:
        sys.exit(f"FAILED ({args.case}, {args.ranks} rank(s)):\n" + "\n".join(h.failures))
    print(f"{args.case} on {args.ranks} rank(s): passed")


if __name__ == "__main__":
    main()
