"""What the test tools (tests/tools, tests/hard) and the benchmarks (bench/) do alike: read
Hooke's text outputs and summary, start ranks under Open MPI, run hooke, write the lattice scene
the benchmarks time, and put a generated table into a page of docs/ between its markers.

The tools in this folder import it directly (a script's own folder is on its path); the
benchmarks put this folder on sys.path first:

    sys.path.insert(0, os.path.join(<the repository>, "tests", "tools"))
    from hooke_tools import read_summary, run
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "scripts"))
# Re-exported: every tool that needs numpy, VTK or matplotlib names the package to install.
from python_needs import need  # noqa: E402,F401

# ---------------------------------------------------------------------------------------------
# Files.


def read_text(path):
    with open(path) as f:
        return f.read()


def write_file(path, data, mode="w"):
    """Writes `data` (text, or bytes with mode "wb") to `path`; returns the path."""
    with open(path, mode) as f:
        f.write(data)
    return path


def read_json(path):
    with open(path) as f:
        return json.load(f)


def write_json(path, data, **kw):
    with open(path, "w") as f:
        json.dump(data, f, **kw)


def read_summary(folder, name="summary.json"):
    """The summary.json a run wrote into its output folder."""
    return read_json(os.path.join(folder, name))


def read_rows(path, skip_blank=True):
    """The words of each line of a whitespace-separated text file. skip_blank=False keeps a
    blank line as an empty row, for the checks that a file holds one record a line and nothing
    else."""
    with open(path) as f:
        return [line.split() for line in f if line.strip() or not skip_blank]


def read_triples(path, skip_blank=True):
    """positions.txt / velocities.txt (x y z a line, no count line) as tuples of floats."""
    return [tuple(float(v) for v in row) for row in read_rows(path, skip_blank)]


def write_counted(path, records):
    """A file in IBAMR's formats (.vertex, .spring, .target, ...): the number of records, then
    one record (a line of text, without its newline) a line. Returns the path."""
    return write_file(path, f"{len(records)}\n" + "".join(r + "\n" for r in records))


def vector_lines(vectors):
    """"x y z" lines that read back as the same doubles (17 significant digits)."""
    return ["%.17g %.17g %.17g" % tuple(v) for v in vectors]


# ---------------------------------------------------------------------------------------------
# Running hooke.

# Open MPI refuses to start as root (as CI and the containers run) unless told twice.
MPI_AS_ROOT = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}


def mpi_env(**extra):
    """This process's environment, with Open MPI allowed to run as root, and `extra`."""
    return dict(os.environ, **MPI_AS_ROOT, **extra)


def mpi_launcher(ranks, mpiexec="mpirun", *options, flag="-np"):
    """The words that start `ranks` ranks of what follows them: --oversubscribe, because the
    tests and benchmarks run more ranks than the machine may have cores; then `options` (a
    binding, say). `flag` is how the rank count is given (Open MPI takes -np and -n alike; each
    tool keeps the one its messages have always shown)."""
    return [mpiexec, "--oversubscribe", *options, flag, str(ranks)]


def run(cmd, **kw):
    """`cmd` run to its end, its output captured as text."""
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def run_or_exit(cmd, **kw):
    """run(cmd); when it fails the tool ends with the command, its exit code and its output."""
    done = run(cmd, **kw)
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)} exited {done.returncode}\n{done.stdout}\n{done.stderr}")
    return done


def run_printed(cmd, **kw):
    """run(cmd), with the command and all it said printed (the test's log shows both)."""
    done = run(cmd, **kw)
    print(" ".join(cmd) + "\n" + done.stdout + done.stderr)
    return done


def run_summary(cmd, out, **kw):
    """A benchmark's run: hooke's summary from the output folder `out` (which `cmd` names);
    a failed run raises subprocess.CalledProcessError."""
    run(cmd, check=True, **kw)
    return read_summary(out)


# ---------------------------------------------------------------------------------------------
# Scenes and pages.

def scene_xml(scene, dt, steps, extra="", comment=None):
    """A scene file's text: the Scene sublist's body (indented for its place), the time step
    and the step count, then `extra` (further sublists); `comment` first, when given."""
    head = f"<!-- {comment} -->\n" if comment else ""
    return f"""{head}<ParameterList name="Hooke">
  <ParameterList name="Scene">
    {scene}
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="{dt!r}"/>
    <Parameter name="Number of Steps" type="int" value="{steps}"/>
  </ParameterList>{extra}
</ParameterList>
"""


def lattice_scene(n, dt, steps, effects=None, quiet=False):
    """The scene of bench/perf_kernels.cpp's lattice, n nodes a side: jittered by 5 % of its
    spacing 0.02, axis links of stiffness 300, face diagonals of 150, nodes of mass 0.001.
    `effects`: the XML of Scene/Effects's sublists (None: no Effects list); `quiet`: no VTK
    frames and no progress lines."""
    lists = "" if effects is None else f"""
    <ParameterList name="Effects">{effects}</ParameterList>"""
    output = "" if not quiet else """
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="0"/>
    <Parameter name="Progress Every" type="int" value="-1"/>
  </ParameterList>"""
    return scene_xml(f"""<ParameterList name="Generator">
      <Parameter name="Nodes X" type="int" value="{n}"/>
      <Parameter name="Nodes Y" type="int" value="{n}"/>
      <Parameter name="Nodes Z" type="int" value="{n}"/>
      <Parameter name="Spacing" type="double" value="0.02"/>
      <Parameter name="Stiffness" type="double" value="300"/>
      <Parameter name="Diagonal Stiffness" type="double" value="150"/>
      <Parameter name="Position Jitter" type="double" value="0.05"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.001"/>{lists}""", dt, steps, output)


def peer_lattice_scene(dt, steps, frames=True):
    """The scene of ../shared/peers/compare.sh's lattice files (net.vertex and net.spring in the
    run's folder) as compare.sh runs Hooke on them: its node mass 0.001, Newton to 1e-10, no
    progress lines; frames=False: no VTK frames either."""
    quiet = """
    <Parameter name="VTK Every" type="int" value="0"/>""" if not frames else ""
    return scene_xml("""<Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Node Mass" type="double" value="0.001"/>""", dt, steps, f"""
  <ParameterList name="Nonlinear Solver">
    <Parameter name="Relative Tolerance" type="double" value="1e-10"/>
  </ParameterList>
  <ParameterList name="Output">{quiet}
    <Parameter name="Progress Every" type="int" value="-1"/>
  </ParameterList>""")


def add_bench_options(parser, repo, name, generated_help):
    """A benchmark's usual options: --hooke (build/bin/hooke), --generated, --runs (its runs'
    folder, peer-runs/`name`), --json (its data, docs/performance/`name`.json), --from-json and
    --out."""
    parser.add_argument("--hooke", default=os.path.join(repo, "build", "bin", "hooke"))
    parser.add_argument("--generated", action="store_true", help=generated_help)
    parser.add_argument("--runs", default=os.path.join(repo, "peer-runs", name))
    parser.add_argument("--json", default=os.path.join(repo, "docs", "performance",
                                                       name + ".json"))
    parser.add_argument("--from-json", help="re-render the doc from this data, run nothing")
    parser.add_argument("--out", help="write performance.md here instead of into docs/ (the "
                        "tests), and no data file")


def splice(text, start, end, inner):
    """`text` with what lies between the markers `start` and `end` replaced by `inner`, on lines
    of its own; a marker missing raises ValueError."""
    a = text.index(start) + len(start)
    b = text.index(end, a)
    return text[:a] + "\n" + inner + "\n" + text[b:]


def splice_file(path, start, end, inner):
    """splice() on the file at `path`, in place."""
    write_file(path, splice(read_text(path), start, end, inner))
