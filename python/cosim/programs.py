"""Running the programs: where they are, and one run with live progress and its --json summary."""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import threading
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path

# The programs' progress line (common/output/progress.hpp): "t = 0.123 s / 1.0 s (12.3 %)  21,345 steps/s  ETA 0:42"
PROGRESS = re.compile(r"t = (?P<t>[-+0-9.eE]+) s / (?P<end>[-+0-9.eE]+) s \((?P<percent>[0-9.]+) %\)")


class RunError(RuntimeError):
    """A program that exited non-zero; the message ends with the last lines it wrote on stderr."""

    def __init__(self, command: list[str], returncode: int, stderr_tail: list[str]):
        self.command, self.returncode, self.stderr_tail = command, returncode, stderr_tail
        tail = "\n".join(stderr_tail[-15:])
        super().__init__(f"{Path(command[0]).name} exited with {returncode}: {' '.join(command)}\n{tail}")


def program_path(name: str, bin_dir=None) -> Path:
    """The program `name` (dem, fluid, coupler): in `bin_dir`, else in $COSIM_BIN, else on PATH."""
    folder = bin_dir or os.environ.get("COSIM_BIN")
    if folder:
        path = Path(folder) / name
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such program (bin_dir / COSIM_BIN names the folder of the builds)")
        return path
    found = shutil.which(name)
    if not found:
        raise FileNotFoundError(f"{name}: not on PATH; pass bin_dir= or set COSIM_BIN to the folder of the programs")
    return Path(found)


def program_for(scenario) -> str:
    """`coupler` for a scenario with a fluid section, `dem` for a dry one."""
    return "coupler" if scenario.data.get("fluid") else "dem"


@dataclass
class RunResult:
    out: Path                                       # the run file
    summary: dict                                   # the program's --json summary
    command: list[str] = field(default_factory=list)


def parse_progress(line: str) -> float | None:
    """The fraction done (0 … 1) of a progress line, or None for any other line."""
    m = PROGRESS.search(line)
    return None if m is None else min(1.0, float(m["percent"]) / 100.0)


def _echo(line: str) -> None:
    sys.stderr.write(line + "\n")
    sys.stderr.flush()


def run(scenario, out, *, program: str | None = None, bin_dir=None, force: bool = False, args=(),
        on_line=_echo, on_progress=None, cwd=None) -> RunResult:
    """Runs `scenario` (a cosim.Scenario) with `dem run` (dry) or `coupler run` (with a fluid section), writing the
    run file `out`. Live progress: every line the program writes on stderr goes to `on_line` (default: our
    stderr; the programs print a progress line every 10 s when not on a terminal) and each progress line's
    fraction to `on_progress(fraction)`. Raises RunError when the program fails; returns its --json summary."""
    program = program or program_for(scenario)
    command = [str(program_path(program, bin_dir)), "run", str(scenario.path), "--out", str(out), "--json",
               *scenario.set_arguments(), *(["--force"] if force else []), *map(str, args)]
    tail: deque[str] = deque(maxlen=50)
    with subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd) as proc:
        stdout_chunks: list[str] = []
        reader = threading.Thread(target=lambda: stdout_chunks.append(proc.stdout.read()), daemon=True)
        reader.start()
        try:
            for raw in proc.stderr:
                for line in raw.replace("\r", "\n").splitlines():  # a terminal-style redraw, if any
                    if not line.strip():
                        continue
                    tail.append(line)
                    if on_line:
                        on_line(line)
                    fraction = parse_progress(line)
                    if fraction is not None and on_progress:
                        on_progress(fraction)
            proc.wait()
        except BaseException:
            proc.terminate()   # the program writes a checkpoint if asked to, and stops cleanly on SIGTERM
            proc.wait()
            raise
        reader.join()
    if proc.returncode != 0:
        raise RunError(command, proc.returncode, list(tail))
    lines = [ln for ln in "".join(stdout_chunks).splitlines() if ln.startswith("{")]
    return RunResult(out=Path(out), summary=json.loads(lines[-1]) if lines else {}, command=command)


def sidecar(run_file, *, bin_dir=None, force: bool = False) -> Path:
    """(Re)writes the XDMF sidecar RUN.xmf and its views file RUN.xmf.h5 of the run file RUN.h5 with `dem sidecar`
    (for ParaView; e.g. for a run with output.xdmf: false). An existing sidecar is replaced only with `force`. Raises
    RunError naming the problem; returns the sidecar's (.xmf) path."""
    command = [str(program_path("dem", bin_dir)), "sidecar", str(run_file), *(["--force"] if force else [])]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise RunError(command, done.returncode, done.stderr.splitlines())
    return Path(done.stdout.strip().splitlines()[-1])
