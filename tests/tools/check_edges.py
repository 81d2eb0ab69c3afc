#!/usr/bin/env python3
"""Edge cases of the command line, the inputs, the output paths and the checkpoint
(docs/reliability.md: "Output paths", "Input that is not a text file", "Checkpoint and
restart"). Each case runs real hooke jobs, on --ranks ranks (1: hooke alone, more: through
mpiexec), and asserts the exit code, a text of the message and, where it matters, what is on
disk. Every job runs in a session of its own with a timeout: one that outlives it is killed,
every process of its session, and the case fails as hung.

Cases (--case, repeatable; default all):
  empty-args          hooke "", --restart "", --output-dir "", --linear-solver "", -x -> exit 1
  not-a-file          a FIFO (scene and vertex file; within 10 s), a folder, /dev/zero, gzip,
                      binary -> exit 1 naming what it is; a scene with a UTF-8 BOM -> exit 0
  duplicate-key       a Parameter given twice in a sublist -> exit 1 naming both lines
  deep-nesting        10 000 nested ParameterLists -> exit 1 "nested more than 64 deep"
  long-message        an unknown key of 1 000 000 characters -> exit 1, stderr < 5 000 chars
  repeated-warnings   one spring given 1000 times -> exit 0, three warnings and "... and N more"
  output-paths        '..', absolute, the checkpoint's name, an input's name, a frame's name
                      -> exit 1 naming the key, nothing written
  vtk-names           a 100-character VTK Name; VTK Name sub/run -> a series whose files exist
  lock                a second run into a folder in use -> exit 1 "in use"; with Lock
                      Directory = false and names of its own -> exit 0
  stale-temporaries   name.tmp.PID and .hooke-probe.PID of dead runs removed, other files kept
  restart-history     SIGTERM at ~step 15 of 40, resumed: the .pvd, steps.jsonl and the summary
                      hold steps 0..40 / 1..40 once each
  checkpoint-crafted  a checkpoint announcing 2^62 more nodes (checksum stale, and recomputed)
                      -> exit 1 in 10 s, small memory; time NaN, checksum recomputed -> exit 1
                      "corrupt"
  degenerate          0 nodes -> exit 1 "no nodes"; one free node; two nodes at rest with
                      Update Tolerance = 0 -> exit 0
  solver-lists        NOX, Stratimikos, Belos and Ifpack2 lists that cannot be built -> exit 1,
                      a short message naming the list, nothing written
  huge-lattice        a 1000^3 lattice -> exit 1 within 10 s, "needs about ... GB"
  tiny-normal         Ground Normal {0, 0, 1e-200} -> runs, as with {0, 0, 1}

Exit 0 when every selected case passes; otherwise 1, with one line per failing case (FAILED
<case>: why), after the details (command, exit code, end of the output) of each failure.
"""
import argparse
import gzip
import json
import math
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(REPO, "tests", "failures"))
from check_signal import children, fnv1a, read_checkpoint  # noqa: E402
from hooke_tools import (mpi_env, mpi_launcher, read_summary, read_text,  # noqa: E402
                         read_triples, write_file)
from inject import kill_session, quote, session_processes  # noqa: E402

DEFAULT_SCENE = os.path.join(REPO, "xml-params", "default-scene.xml")
GOOD = os.path.join(REPO, "tests", "bad-input")  # good.xml, good.vertex, good.spring
QUIET = ["--set", "Output/Progress Every=-1"]
GB = 2**30
# Checkpoint header, version 2 (docs/reliability.md), little-endian, no padding: magic 8s,
# version I, fingerprint Q, step q, time d, node count q, vectors I, history dt d, controller
# dt d. These offsets are checked against check_signal.read_checkpoint's reading.
CKP_STEP, CKP_TIME, CKP_NODES = 20, 28, 36


# ---------------------------------------------------------------------------------------------
# Jobs: each in a session of its own, its output in files, never left running.

class Result:
    def __init__(self, argv, code, seconds, stdout, stderr, maxrss_kb, strays, hung_procs):
        self.argv, self.code, self.seconds = argv, code, seconds
        self.stdout, self.stderr, self.maxrss_kb = stdout, stderr, maxrss_kb
        self.strays, self.hung_procs = strays, hung_procs

    @property
    def hung(self):
        return self.code is None

    @property
    def output(self):
        return self.stderr + self.stdout

    def describe(self):
        what = (f"HUNG: killed after {self.seconds:.1f} s" if self.hung
                else f"exit {self.code} after {self.seconds:.1f} s")
        lines = [f"  $ {' '.join(quote(a)[:300] for a in self.argv)}", f"  {what}"]
        for title, procs in (("still running when killed", self.hung_procs),
                             ("left running after the job ended (killed)", self.strays)):
            if procs:
                lines.append(f"  processes {title}:")
                lines += [f"    {pid} {cmd[:200]}" for pid, cmd in procs]
        tail = self.output.strip().splitlines()[-20:]
        if tail:
            lines.append("  output (last 20 lines):")
            lines += ["    " + line[:400] for line in tail]
        return "\n".join(lines)


class Job:
    """A job started in a session of its own; finish() waits for it (or kills it)."""

    def __init__(self, argv, env, cwd=None):
        self.argv = argv
        self.out = tempfile.TemporaryFile(mode="w+", prefix="hooke-edges-out-")
        self.err = tempfile.TemporaryFile(mode="w+", prefix="hooke-edges-err-")
        self.start = time.monotonic()
        self.proc = subprocess.Popen(argv, cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                                     stdout=self.out, stderr=self.err, start_new_session=True)
        self.pid = self.proc.pid
        self.code = None
        self.rusage = None
        self.result = None

    def poll(self):
        """The exit code once the process has ended (reaped with its resource usage), else None."""
        if self.code is None:
            pid, status, rusage = os.wait4(self.pid, os.WNOHANG)
            if pid == self.pid:
                self.code = os.waitstatus_to_exitcode(status)
                self.rusage = rusage
                self.proc.returncode = self.code  # reaped here, not by Popen
        return self.code

    def finish(self, timeout):
        if self.result is not None:
            return self.result
        hung_procs, strays = [], []
        deadline = self.start + timeout
        while self.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)
        seconds = time.monotonic() - self.start
        if self.code is None:
            hung_procs = session_processes(self.pid)
        else:
            # mpiexec is gone; its ranks must be too (allow them a moment to be reaped).
            until = time.monotonic() + 3
            while session_processes(self.pid) and time.monotonic() < until:
                time.sleep(0.05)
            strays = session_processes(self.pid)
        kill_session(self.pid)
        if self.code is None:
            try:
                os.killpg(self.pid, signal.SIGKILL)
            except OSError:
                pass
            os.waitpid(self.pid, 0)
        outputs = []
        for f in (self.out, self.err):
            f.seek(0)
            outputs.append(f.read())
            f.close()
        maxrss = self.rusage.ru_maxrss if self.rusage else None
        self.result = Result(self.argv, self.code, seconds, outputs[0], outputs[1], maxrss,
                             strays, hung_procs)
        return self.result


# ---------------------------------------------------------------------------------------------
# Cases' plumbing.

class Case:
    def __init__(self, name, args, env, tmp):
        self.name, self.args, self.env, self.tmp = name, args, env, tmp
        self.failures = []
        self.details = []

    def hooke(self, words):
        """The command line that runs hooke with `words` on the case's rank count."""
        if self.args.ranks == 1:
            return [self.args.hooke] + list(words)
        return mpi_launcher(self.args.ranks, self.args.mpiexec, flag="-n") + [
            self.args.hooke] + list(words)

    def start(self, words, cwd=None):
        return Job(self.hooke(words), self.env, cwd)

    def run(self, words, timeout=60, cwd=None):
        return self.start(words, cwd).finish(timeout)

    def fail(self, label, why, result=None):
        self.failures.append(f"{label}: {why}")
        self.details.append(f"{label}: {why}" + (f"\n{result.describe()}" if result else ""))

    def expect(self, label, result, code, contains=(), limit=None):
        """Exit code, no hang, no process left behind, each text of `contains` in the output,
        and (with `limit`) the wall time. True when all hold; one failure (with the command and
        the end of its output) for all that do not."""
        if result.hung:
            self.fail(label, f"hung (killed after {result.seconds:.0f} s), expected exit {code}",
                      result)
            return False
        why = []
        if result.code != code:
            why.append(f"killed by {signal.Signals(-result.code).name}" if result.code < 0
                       else f"exit {result.code}")
            why[-1] += f", expected {code}"
        missing = [t for t in contains if t not in result.output]
        if missing:
            why.append(f"the message lacks {', '.join(repr(t[:80]) for t in missing)}")
        if limit is not None and result.seconds > limit:
            why.append(f"took {result.seconds:.1f} s, the bound is {limit:.0f} s")
        if result.strays:
            why.append("processes were left running after the job ended")
        said = next((line for line in result.output.splitlines()
                     if line.startswith("hooke: error")), "")
        memory = f", {result.maxrss_kb // 1024} MiB peak" if result.maxrss_kb else ""
        print(f"  {label[:100]}: exit {result.code} in {result.seconds:.1f} s{memory}"
              + (f" -- {said[:200]}" if said else ""))
        if why:
            self.fail(label, "; ".join(why), result)
        return not why

    def nothing_written(self, label, folder, before=()):
        """`folder` holds no file but those of `before` (it need not exist)."""
        new = sorted(set(listing(folder)) - set(before))
        if new:
            self.fail(label, f"wrote {new[:10]} into {folder}")
            return False
        return True


def own_message(output):
    """The output without mpiexec's own banners (blocks between lines of dashes)."""
    kept, banner = [], False
    for line in output.splitlines():
        if re.fullmatch(r"-{20,}", line.strip()):
            banner = not banner
            continue
        if not banner:
            kept.append(line)
    return "\n".join(kept).strip()


def listing(folder):
    """Every file under `folder`, relative to it ([] if it does not exist)."""
    found = []
    for root, _, files in os.walk(folder):
        found += [os.path.relpath(os.path.join(root, f), folder) for f in files]
    return sorted(found)


def tiny_scene(folder, name="scene.xml", vertex="good.vertex", spring="good.spring", extra=""):
    """A scene of tests/bad-input's 3 nodes and 2 springs (or given files), copied into
    `folder`; `extra` is XML added inside the root list."""
    os.makedirs(folder, exist_ok=True)
    for f in ("good.vertex", "good.spring"):
        if not os.path.exists(os.path.join(folder, f)):
            shutil.copy(os.path.join(GOOD, f), folder)
    return write_file(os.path.join(folder, name), f"""<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="{vertex}"/>
    <Parameter name="Spring File" type="string" value="{spring}"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Number of Steps" type="int" value="5"/>
  </ParameterList>
{extra}</ParameterList>
""")


def datasets(pvd):
    """(timestep, file) of every DataSet the series lists."""
    root = ET.parse(pvd).getroot()
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


def check_series(c, label, pvd, count):
    """The series lists `count` DataSets, distinct, each an existing file relative to the .pvd,
    at increasing times. Returns the files."""
    try:
        listed = datasets(pvd)
    except (OSError, ET.ParseError, TypeError, ValueError) as e:
        c.fail(label, f"{pvd} does not parse: {e}")
        return []
    files = [f for _, f in listed]
    folder = os.path.dirname(pvd)
    missing = [f for f in files if not os.path.isfile(os.path.join(folder, f))]
    if len(listed) != count or len(set(files)) != count:
        c.fail(label, f"{os.path.basename(pvd)} lists {len(listed)} DataSets "
                      f"({len(set(files))} distinct files), expected {count}")
    if missing:
        c.fail(label, f"{os.path.basename(pvd)} lists files that are not there (relative to it): "
                      f"{missing[:5]}")
    times = [t for t, _ in listed]
    if any(b <= a for a, b in zip(times, times[1:])):
        c.fail(label, f"{os.path.basename(pvd)}: times not increasing: {times}")
    return files


def step_numbers(path):
    with open(path) as f:
        return [json.loads(line)["step"] for line in f if line.strip()]


def wait_for(job, predicate, timeout):
    """Until predicate() holds; False if the job ended first or the time ran out."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        if job.poll() is not None:
            return predicate()
        time.sleep(0.02)
    return False


def signal_job(c, job, sig):
    """Signals the job: hooke itself on one rank, else one rank under mpiexec (the last), as
    check_signal.py's rank-sigterm does. Returns the pid signalled or None."""
    if c.args.ranks == 1:
        target = job.pid
    else:
        ranks = []
        deadline = time.monotonic() + 10
        while len(ranks) < c.args.ranks and time.monotonic() < deadline:
            ranks = children(job.pid)
            time.sleep(0.05)
        if len(ranks) != c.args.ranks:
            return None
        target = ranks[-1]
    os.kill(target, sig)
    return target


def line_count(path):
    try:
        with open(path, "rb") as f:
            return f.read().count(b"\n")
    except OSError:
        return 0


# ---------------------------------------------------------------------------------------------
# The cases.

def case_empty_args(c):
    scene = tiny_scene(os.path.join(c.tmp, "scene"))
    runs = [([""], "empty path"),
            ([scene, "--restart", ""], "empty value"),
            ([scene, "--output-dir", ""], "empty value"),
            ([scene, "--linear-solver", ""], "empty value"),
            (["-x"], "unknown option")]
    for i, (words, message) in enumerate(runs):
        cwd = os.path.join(c.tmp, f"cwd{i}")  # the default hooke-output would appear here
        os.makedirs(cwd)
        label = "hooke " + " ".join(quote(w) for w in words)
        r = c.run(words + QUIET, timeout=30, cwd=cwd)
        c.expect(label, r, 1, [message], limit=10)
        c.nothing_written(label, cwd)


def case_not_a_file(c):
    folder = os.path.join(c.tmp, "in")
    good = tiny_scene(folder)
    out = os.path.join(c.tmp, "out")
    fifo = os.path.join(folder, "fifo.xml")
    os.mkfifo(fifo)
    os.mkfifo(os.path.join(folder, "fifo.vertex"))
    fifo_vertex = tiny_scene(folder, "fifo-vertex.xml", vertex="fifo.vertex")
    directory = os.path.join(folder, "folder.xml")
    os.makedirs(directory)
    with open(good, "rb") as f:
        scene_bytes = f.read()
    gz = write_file(os.path.join(folder, "gz.xml"), gzip.compress(scene_bytes), "wb")
    binary = write_file(os.path.join(folder, "binary.xml"),
                        scene_bytes[:40] + b"\0\0\0\x01\x02" + scene_bytes[40:], "wb")
    bom = write_file(os.path.join(folder, "bom.xml"), b"\xef\xbb\xbf" + scene_bytes, "wb")
    runs = [("a FIFO as the scene", fifo, 1, ["FIFO", "fifo.xml"]),
            ("a FIFO as the vertex file", fifo_vertex, 1, ["FIFO", "fifo.vertex"]),
            ("a folder as the scene", directory, 1, ["is a folder"]),
            ("/dev/zero as the scene", "/dev/zero", 1, ["device"]),
            ("a gzip of a valid scene", gz, 1, ["gzip"]),
            ("a binary file with NUL bytes", binary, 1, ["binary"]),
            ("a valid scene after a UTF-8 BOM", bom, 0, [])]
    for label, scene, code, message in runs:
        shutil.rmtree(out, ignore_errors=True)
        r = c.run([scene, "--output-dir", out] + QUIET, timeout=10 if code else 60)
        c.expect(label, r, code, message, limit=10 if code else None)
        if code:
            c.nothing_written(label, out)
        elif r.code == 0:
            summary = read_summary(out)
            if summary.get("status") != "completed":
                c.fail(label, f"summary status {summary.get('status')!r}")


def case_duplicate_key(c):
    folder = os.path.join(c.tmp, "in")
    tiny_scene(folder)
    scene = write_file(os.path.join(folder, "twice.xml"), """<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="good.vertex"/>
    <Parameter name="Spring File" type="string" value="good.spring"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Number of Steps" type="int" value="5"/>
    <Parameter name="Time Step" type="double" value="0.01"/>
    <Parameter name="Number of Steps" type="int" value="6"/>
  </ParameterList>
</ParameterList>
""")
    out = os.path.join(c.tmp, "out")
    r = c.run([scene, "--output-dir", out] + QUIET, timeout=30)
    label = "'Number of Steps' on lines 7 and 9"
    c.expect(label, r, 1, ["given twice (first on line 7)", "twice.xml:9", "Number of Steps"])
    c.nothing_written(label, out)


def case_deep_nesting(c):
    depth = 10000
    scene = write_file(os.path.join(c.tmp, "deep.xml"),
                       '<ParameterList name="Hooke">\n'
                       + "".join(f'<ParameterList name="L{i}">\n' for i in range(depth))
                       + "</ParameterList>\n" * depth + "</ParameterList>\n")
    out = os.path.join(c.tmp, "out")
    r = c.run([scene, "--output-dir", out] + QUIET, timeout=30)
    label = f"{depth} nested ParameterLists"
    c.expect(label, r, 1, ["nested more than 64 deep"])
    c.nothing_written(label, out)


def case_long_message(c):
    key = "k" * 1000000
    scene = write_file(os.path.join(c.tmp, "long.xml"), f"""<ParameterList name="Hooke">
  <ParameterList name="Output">
    <Parameter name="{key}" type="int" value="1"/>
  </ParameterList>
</ParameterList>
""")
    out = os.path.join(c.tmp, "out")
    r = c.run([scene, "--output-dir", out] + QUIET, timeout=30)
    label = "an unknown key of 1 000 000 characters"
    c.expect(label, r, 1, ["unknown key"])
    if len(r.stderr) >= 5000:
        c.fail(label, f"stderr is {len(r.stderr)} characters, expected < 5000")
    c.nothing_written(label, out)


def case_repeated_warnings(c):
    folder = os.path.join(c.tmp, "in")
    copies = 1000
    os.makedirs(folder)
    write_file(os.path.join(folder, "three.vertex"), "3\n0 0 0\n1 0 0\n0 1 0\n")
    write_file(os.path.join(folder, "repeated.spring"), f"{copies}\n" + "0 1 10 1\n" * copies)
    scene = tiny_scene(folder, vertex="three.vertex", spring="repeated.spring")
    out = os.path.join(c.tmp, "out")
    r = c.run([scene, "--output-dir", out] + QUIET, timeout=60)
    label = f"one spring given {copies} times"
    if not c.expect(label, r, 0):
        return
    lines = [line for line in r.output.splitlines()
             if "warning" in line and "repeated.spring" in line]
    more = [line for line in lines if re.search(r"\.\.\. and \d+ more", line)]
    single = [line for line in lines if line not in more]
    if len(lines) > 12:
        c.fail(label, f"{len(lines)} warning lines name the spring file, expected at most 12")
    # 1000 copies: 999 repeat the first; the count line must account for the rest of them.
    expected = copies - 1 - len(single)
    if len(more) != 1 or f"... and {expected} more" not in more[0]:
        c.fail(label, f"expected one '... and {expected} more' line after {len(single)} "
                      f"warnings, found {more}")


def case_output_paths(c):
    folder = os.path.join(c.tmp, "in")
    scene = tiny_scene(folder)
    outside = os.path.join(c.tmp, "x.txt")
    absolute = os.path.join(c.tmp, "abs.json")
    runs = [("Positions File=../x.txt", "out", [("Output/Positions File", "../x.txt")],
             ["Positions File"]),
            ("an absolute Summary File", "out", [("Output/Summary File", absolute)],
             ["Summary File"]),
            ("Summary File = the checkpoint", "out", [("Output/Summary File", "checkpoint.hkp")],
             ["Summary File", "Checkpoint/File"]),
            ("Positions File = the scene's vertex file, in the scene's folder", folder,
             [("Output/Positions File", "good.vertex")], ["Positions File", "good.vertex"]),
            ("Positions File = a frame's name", "out",
             [("Output/Positions File", "hooke_000000.vtu"), ("Output/VTK Every", "1")],
             ["Positions File"])]
    for label, out, sets, message in runs:
        out = out if os.path.isabs(out) else os.path.join(c.tmp, out)
        shutil.rmtree(os.path.join(c.tmp, "out"), ignore_errors=True)
        before = listing(out)
        vertex = read_text(os.path.join(folder, "good.vertex"))
        words = [scene, "--output-dir", out] + QUIET
        for key, value in sets:
            words += ["--set", f"{key}={value}"]
        r = c.run(words, timeout=30)
        c.expect(label, r, 1, message)
        c.nothing_written(label, out, before)
        for stray in (outside, absolute):
            if os.path.exists(stray):
                c.fail(label, f"wrote {stray}")
                os.remove(stray)
        if read_text(os.path.join(folder, "good.vertex")) != vertex:
            c.fail(label, "the vertex file (an input) was changed")


def case_vtk_names(c):
    long_name = ("frames-" + "n" * 100)[:100]
    runs = [(f"VTK Name of {len(long_name)} characters", long_name),
            ("VTK Name = sub/run", "sub/run")]
    for label, name in runs:
        out = os.path.join(c.tmp, "out-" + name.replace("/", "-")[:20])
        r = c.run([DEFAULT_SCENE, "--output-dir", out, "--set", f"Output/VTK Name={name}",
                   "--set", "Output/VTK Every=10"] + QUIET, timeout=120)
        if not c.expect(label, r, 0):
            continue
        vtus = [f for f in listing(out) if f.endswith(".vtu")]
        if len(vtus) != 5:
            c.fail(label, f"{len(vtus)} .vtu files, expected 5: {vtus[:6]}")
        pvd = os.path.join(out, name + ".pvd")
        if not os.path.isfile(pvd):
            c.fail(label, f"no {name}.pvd; the folder holds {listing(out)[:8]}")
            continue
        files = check_series(c, label, pvd, 5)
        base = os.path.basename(name)
        if files and not all(os.path.basename(f).startswith(base + "_") for f in files):
            c.fail(label, f"frames not named {base}_NNNNNN.vtu: {files[:2]}")


def case_lock(c):
    out = os.path.join(c.tmp, "out")
    first = c.start([DEFAULT_SCENE, "--output-dir", out,
                     "--set", "Time Integration/Number of Steps=2000"] + QUIET)
    steps = os.path.join(out, "steps.jsonl")
    try:
        if not wait_for(first, lambda: os.path.exists(steps), 60):
            r = first.finish(5)
            c.fail("the first, long run", "never wrote steps.jsonl", r)
            return
        r = c.run([DEFAULT_SCENE, "--output-dir", out,
                   "--set", "Time Integration/Number of Steps=5"] + QUIET, timeout=30)
        c.expect("a second run into the folder", r, 1, ["in use"], limit=10)
        own = ["--set", "Output/Lock Directory=false",
               "--set", "Output/Summary File=b-summary.json",
               "--set", "Output/Positions File=b-positions.txt",
               "--set", "Output/Velocities File=b-velocities.txt",
               "--set", "Output/Steps File=b-steps.jsonl",
               "--set", "Checkpoint/File=b-checkpoint.hkp",
               "--set", "Output/VTK Every=0"]
        label = "a second run with Lock Directory = false and names of its own"
        r = c.run([DEFAULT_SCENE, "--output-dir", out,
                   "--set", "Time Integration/Number of Steps=5"] + own + QUIET, timeout=120)
        if c.expect(label, r, 0):
            try:
                summary = read_summary(out, "b-summary.json")
                if summary.get("status") != "completed" or len(summary.get("steps", [])) != 5:
                    c.fail(label, f"b-summary.json: status {summary.get('status')!r}, "
                                  f"{len(summary.get('steps', []))} steps")
            except (OSError, ValueError) as e:
                c.fail(label, f"b-summary.json: {e}")
        if first.poll() is not None:
            c.fail("the first, long run", "ended before it was signalled", first.finish(1))
            return
        if signal_job(c, first, signal.SIGTERM) is None:
            c.fail("the first, long run", "its ranks were not found under mpiexec")
        r = first.finish(120)
        label = "the first run, SIGTERMed after the others"
        if c.expect(label, r, 128 + signal.SIGTERM, ["interrupted by SIGTERM"]):
            summary = read_summary(out)
            if summary.get("status") != "interrupted":
                c.fail(label, f"summary status {summary.get('status')!r}")
    finally:
        first.finish(0)  # kills it if it is still running


def case_stale_temporaries(c):
    scene = tiny_scene(os.path.join(c.tmp, "in"))
    out = os.path.join(c.tmp, "out")
    os.makedirs(out)
    stale = ["positions.txt.tmp.999999", ".hooke-probe.999998"]
    for name in stale:
        write_file(os.path.join(out, name), "left by a killed run\n")
    write_file(os.path.join(out, "keep.txt"), "the user's\n")
    r = c.run([scene, "--output-dir", out] + QUIET, timeout=60)
    label = "a run into a folder with stale temporaries"
    if not c.expect(label, r, 0):
        return
    left = [n for n in stale if os.path.exists(os.path.join(out, n))]
    if left:
        c.fail(label, f"left {left}")
    if not os.path.exists(os.path.join(out, "keep.txt")) or \
            read_text(os.path.join(out, "keep.txt")) != "the user's\n":
        c.fail(label, "keep.txt was removed or changed")
    temporaries = [f for f in listing(out) if ".tmp." in f or ".hooke-probe." in f]
    if temporaries:
        c.fail(label, f"temporaries after the run: {temporaries}")


def case_restart_history(c):
    out = os.path.join(c.tmp, "out")
    steps_file = os.path.join(out, "steps.jsonl")
    words = [DEFAULT_SCENE, "--output-dir", out, "--set", "Output/VTK Every=1",
             "--set", "Time Integration/Number of Steps=40"] + QUIET
    job = c.start(words)
    try:
        if not wait_for(job, lambda: line_count(steps_file) >= 15, 120):
            c.fail("the first part", f"ended or stalled before 15 steps "
                                     f"({line_count(steps_file)} in steps.jsonl)", job.finish(5))
            return
        if signal_job(c, job, signal.SIGTERM) is None:
            c.fail("the first part", "its ranks were not found under mpiexec")
        r = job.finish(120)
    finally:
        job.finish(0)  # kills it if it is still running
    if not c.expect("the first part, SIGTERMed after ~15 steps", r, 128 + signal.SIGTERM,
                    ["interrupted by SIGTERM"]):
        return
    checkpoint = os.path.join(out, "checkpoint.hkp")
    try:
        step = read_checkpoint(checkpoint)[0]
    except (OSError, ValueError) as e:
        c.fail("the first part", f"its checkpoint is not valid: {e}")
        return
    r = c.run(words + ["--restart", checkpoint], timeout=180)
    label = f"resumed from step {step}"
    if not c.expect(label, r, 0):
        return
    pvd = os.path.join(out, "hooke.pvd")
    files = check_series(c, label, pvd, 41)
    wanted = [f"hooke_{s:06d}.vtu" for s in range(41)]
    if files and files != wanted:
        c.fail(label, f"hooke.pvd lists {files[:3]}...{files[-3:]}, expected hooke_000000.vtu "
                      f"... hooke_000040.vtu in order")
    try:
        recorded = step_numbers(steps_file)
    except (OSError, ValueError, KeyError) as e:
        c.fail(label, f"steps.jsonl: {e}")
        recorded = None
    if recorded is not None and recorded != list(range(1, 41)):
        c.fail(label, f"steps.jsonl holds {len(recorded)} lines, steps {compress(recorded)}, "
                      f"expected 1..40 once each")
    try:
        summary = read_summary(out)
    except (OSError, ValueError) as e:
        c.fail(label, f"summary.json: {e}")
        return
    listed = [s.get("step") for s in summary.get("steps", [])]
    if listed != list(range(1, 41)):
        c.fail(label, f"summary.json 'steps' holds {len(listed)} records, steps "
                      f"{compress(listed)}, expected 1..40")
    if summary.get("restarted_from_step") != step:
        c.fail(label, f"summary.json restarted_from_step = "
                      f"{summary.get('restarted_from_step')!r}, the checkpoint's step is {step}")
    if summary.get("status") != "completed":
        c.fail(label, f"summary status {summary.get('status')!r}")


def compress(numbers):
    """[1, 2, 3, 7, 8] -> '1-3, 7-8' (for messages)."""
    runs = []
    for n in numbers:
        if runs and isinstance(n, int) and isinstance(runs[-1][1], int) and n == runs[-1][1] + 1:
            runs[-1][1] = n
        else:
            runs.append([n, n])
    return ", ".join(str(a) if a == b else f"{a}-{b}" for a, b in runs) or "none"


def case_checkpoint_crafted(c):
    made = os.path.join(c.tmp, "made")
    r = c.run([DEFAULT_SCENE, "--output-dir", made, "--set", "Checkpoint/Every=10",
               "--set", "Time Integration/Number of Steps=10", "--set", "Output/VTK Every=0"]
              + QUIET, timeout=120)
    if not c.expect("making a checkpoint", r, 0):
        return
    source = os.path.join(made, "checkpoint.hkp")
    try:
        step, when, nodes, _ = read_checkpoint(source)
    except (OSError, ValueError) as e:
        c.fail("making a checkpoint", f"not valid: {e}")
        return
    with open(source, "rb") as f:
        data = bytearray(f.read())
    # The offsets, against the format as read_checkpoint reads it.
    offsets_ok = (struct.calcsize("<8sIQ") == CKP_STEP and struct.calcsize("<8sIQq") == CKP_TIME
                  and struct.calcsize("<8sIQqd") == CKP_NODES
                  and struct.unpack_from("<q", data, CKP_STEP)[0] == step
                  and struct.unpack_from("<d", data, CKP_TIME)[0] == when
                  and struct.unpack_from("<q", data, CKP_NODES)[0] == nodes == 4096)
    if not offsets_ok:
        c.fail("the checkpoint's layout", f"step/time/nodes not at bytes {CKP_STEP}/{CKP_TIME}/"
                                          f"{CKP_NODES} (read: {step}, {when}, {nodes})")
        return

    def crafted(name, offset, fmt, value, fix_checksum):
        blob = bytearray(data)
        struct.pack_into(fmt, blob, offset, value)
        if fix_checksum:
            struct.pack_into("<Q", blob, len(blob) - 8, fnv1a(bytes(blob[:-8])))
        return write_file(os.path.join(c.tmp, name), bytes(blob), "wb")

    # Bit 62: 2^62 + 4096 nodes, so 2 vectors x 3 x 8 bytes x nodes wraps modulo 2^64 to the
    # true size; a size check that overflows would take the header at its word.
    huge = nodes | (1 << 62)
    runs = [("node count with bit 62 set, checksum stale", "huge-stale.hkp", CKP_NODES, "<q",
             huge, False, []),
            ("node count with bit 62 set, checksum recomputed", "huge-summed.hkp", CKP_NODES,
             "<q", huge, True, []),
            ("time NaN, checksum recomputed", "nan-time.hkp", CKP_TIME, "<d", math.nan, True,
             ["corrupt"])]
    for label, name, offset, fmt, value, fix, message in runs:
        path = crafted(name, offset, fmt, value, fix)
        out = os.path.join(c.tmp, "out-" + name)
        r = c.run([DEFAULT_SCENE, "--restart", path, "--output-dir", out,
                   "--set", "Time Integration/Number of Steps=20"] + QUIET, timeout=30)
        c.expect(label, r, 1, [name] + message, limit=10)
        if r.maxrss_kb is not None and r.maxrss_kb * 1024 >= GB:
            c.fail(label, f"peak memory {r.maxrss_kb / 2**20:.1f} GB, expected < 1 GB")
        c.nothing_written(label, out)


def case_degenerate(c):
    folder = os.path.join(c.tmp, "in")
    os.makedirs(folder)
    write_file(os.path.join(folder, "none.vertex"), "0\n")
    write_file(os.path.join(folder, "none.spring"), "0\n")
    write_file(os.path.join(folder, "one.vertex"), "1\n0 0 0\n")
    write_file(os.path.join(folder, "two.vertex"), "2\n0 0 0\n1 0 0\n")
    write_file(os.path.join(folder, "two.spring"), "1\n0 1 10 1\n")
    runs = [("0 nodes", "none.vertex", "none.spring", [], 1, ["no nodes"]),
            ("one node at the origin, no springs", "one.vertex", "none.spring", [], 0, []),
            ("two nodes at rest, a spring at rest length, Update Tolerance = 0", "two.vertex",
             "two.spring", ["--set", "Nonlinear Solver/Update Tolerance=0"], 0, [])]
    for i, (label, vertex, spring, sets, code, message) in enumerate(runs):
        scene = tiny_scene(folder, f"scene{i}.xml", vertex=vertex, spring=spring)
        out = os.path.join(c.tmp, f"out{i}")
        r = c.run([scene, "--output-dir", out] + sets + QUIET, timeout=60)
        if not c.expect(label, r, code, message):
            continue
        if code:
            c.nothing_written(label, out)
            continue
        want = [tuple(float(v) for v in line.split())
                for line in read_text(os.path.join(folder, vertex)).splitlines()[1:]]
        try:
            got = read_triples(os.path.join(out, "positions.txt"))
            speeds = read_triples(os.path.join(out, "velocities.txt"))
        except (OSError, ValueError) as e:
            c.fail(label, f"outputs: {e}")
            continue
        if got != want or any(v != 0 for row in speeds for v in row):
            c.fail(label, f"the nodes moved: positions {got[:2]}, velocities {speeds[:2]}")


def case_solver_lists(c):
    sets = [("Nonlinear Solver/NOX/Nonlinear Solver=Tensor Based", "Nonlinear Solver/NOX"),
            ("Nonlinear Solver/NOX/Line Search/Method=Bogus", "Line Search"),
            ("Linear Solver/Preconditioner Type=ML", "Preconditioner Type"),
            ("Linear Solver/Linear Solver Type=AztecOO", "Linear Solver Type"),
            ("Linear Solver/Linear Solver Types/Belos/Solver Type=Bogus", "Belos"),
            ("Linear Solver/Linear Solver Types/Belos/Solver Types/Pseudo Block CG/Bogus=1",
             "Pseudo Block CG"),
            ("Linear Solver/Preconditioner Type=Ifpack2",
             "Linear Solver/Preconditioner Types/Ifpack2/Ifpack2 Settings/relaxation: bogus=1",
             "Ifpack2 Settings"),
            ("Linear Solver/Preconditioner Type=Block Gauss-Seidel",
             "Linear Solver/Preconditioner Types/Block Gauss-Seidel/Sweeps=2",
             "Block Gauss-Seidel")]
    for i, (*settings, names) in enumerate(sets):
        setting = " ".join(settings)
        out = os.path.join(c.tmp, f"out{i}")
        words = [w for s in settings for w in ("--set", s)]
        r = c.run([DEFAULT_SCENE, "--output-dir", out] + words + QUIET, timeout=60)
        c.expect(setting, r, 1, [names])
        message = own_message(r.output)
        if len(message) >= 600:
            c.fail(setting, f"the message is {len(message)} characters, expected < 600: "
                            f"{message[:200]!r}...")
        c.nothing_written(setting, out)


def case_huge_lattice(c):
    out = os.path.join(c.tmp, "out")
    words = [DEFAULT_SCENE, "--output-dir", out] + QUIET
    for axis in "XYZ":
        words += ["--set", f"Scene/Generator/Nodes {axis}=1000"]
    r = c.run(words, timeout=30)
    label = "a 1000 x 1000 x 1000 lattice"
    c.expect(label, r, 1, ["needs about", "GB"], limit=10)
    if r.maxrss_kb is not None and r.maxrss_kb * 1024 >= GB:
        c.fail(label, f"peak memory {r.maxrss_kb / 2**20:.1f} GB before refusing, expected < 1 GB")
    c.nothing_written(label, out)


def case_tiny_normal(c):
    def scene(name, normal):
        return write_file(os.path.join(c.tmp, name), f"""<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Lattice"/>
      <Parameter name="Nodes X" type="int" value="3"/>
      <Parameter name="Nodes Y" type="int" value="3"/>
      <Parameter name="Nodes Z" type="int" value="3"/>
      <Parameter name="Spacing" type="double" value="0.02"/>
      <Parameter name="Stiffness" type="double" value="400"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.001"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Ground">
        <Parameter name="Normal" type="Array(double)" value="{normal}"/>
        <Parameter name="Offset" type="double" value="-0.01"/>
        <Parameter name="Stiffness" type="double" value="5000"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.002"/>
    <Parameter name="Number of Steps" type="int" value="60"/>
  </ParameterList>
</ParameterList>
""")
    results = {}
    # The lattice falls 1 cm onto the ground in ~23 steps; without a ground it would reach
    # z = -0.07 by step 60.
    for label, name, normal in (("Normal {0, 0, 1e-200}", "tiny.xml", "{0, 0, 1e-200}"),
                                ("Normal {0, 0, 1}", "unit.xml", "{0, 0, 1}")):
        out = os.path.join(c.tmp, "out-" + name)
        r = c.run([scene(name, normal), "--output-dir", out] + QUIET, timeout=60)
        if not c.expect(label, r, 0):
            continue
        try:
            results[name] = read_triples(os.path.join(out, "positions.txt"))
        except (OSError, ValueError) as e:
            c.fail(label, f"positions.txt: {e}")
            continue
        rows = results[name]
        if not all(math.isfinite(v) for row in rows for v in row):
            c.fail(label, "non-finite positions")
        elif min(row[2] for row in rows) < -0.02:
            c.fail(label, f"the lattice fell through the ground: lowest z "
                          f"{min(row[2] for row in rows):.4f}")
    if len(results) == 2:
        a, b = results["tiny.xml"], results["unit.xml"]
        worst = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))
        if len(a) != len(b) or worst > 1e-9:
            c.fail("Normal {0, 0, 1e-200}", f"ends {worst:.2e} from the run with {{0, 0, 1}}")


CASES = {
    "empty-args": case_empty_args,
    "not-a-file": case_not_a_file,
    "duplicate-key": case_duplicate_key,
    "deep-nesting": case_deep_nesting,
    "long-message": case_long_message,
    "repeated-warnings": case_repeated_warnings,
    "output-paths": case_output_paths,
    "vtk-names": case_vtk_names,
    "lock": case_lock,
    "stale-temporaries": case_stale_temporaries,
    "restart-history": case_restart_history,
    "checkpoint-crafted": case_checkpoint_crafted,
    "degenerate": case_degenerate,
    "solver-lists": case_solver_lists,
    "huge-lattice": case_huge_lattice,
    "tiny-normal": case_tiny_normal,
}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--hooke", required=True)
    p.add_argument("--mpiexec", default="mpiexec")
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--case", action="append", choices=CASES, default=None,
                   help="a case to run (repeatable; default: all)")
    p.add_argument("--keep", action="store_true", help="keep the work folder, print its path")
    args = p.parse_args()
    if args.ranks < 1:
        p.error("--ranks must be at least 1")
    args.hooke = os.path.abspath(args.hooke)
    if not os.access(args.hooke, os.X_OK):
        sys.exit(f"FAILED: {args.hooke} is not an executable file")
    # Open MPI refuses root unless told (tests/CMakeLists.txt does too).
    env = mpi_env() if os.geteuid() == 0 else dict(os.environ)
    selected = args.case or list(CASES)
    work = tempfile.mkdtemp(prefix="hooke-edges-")
    failed = []
    try:
        for name in dict.fromkeys(selected):
            tmp = os.path.join(work, name)
            os.makedirs(tmp)
            c = Case(name, args, env, tmp)
            start = time.monotonic()
            try:
                CASES[name](c)
            except Exception as e:  # the harness's own error fails the case, not the rest
                c.fail("harness", f"{type(e).__name__}: {e}")
            seconds = time.monotonic() - start
            if c.failures:
                print(f"{name} on {args.ranks} rank(s): FAILED ({seconds:.1f} s)")
                for detail in c.details:
                    print("  " + detail.replace("\n", "\n  "))
                failed.append((name, c.failures))
            else:
                print(f"{name} on {args.ranks} rank(s): passed ({seconds:.1f} s)")
            sys.stdout.flush()
    finally:
        if args.keep:
            print(f"work folder kept: {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)
    if failed:
        print()
        for name, failures in failed:
            print(f"FAILED {name}: " + "; ".join(f.replace("\n", " ") for f in failures))
        sys.exit(1)
    print(f"all {len(selected)} case(s) passed on {args.ranks} rank(s)")


if __name__ == "__main__":
    main()
