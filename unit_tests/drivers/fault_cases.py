"""Faults end cleanly: each case runs the real driver on several ranks, under
a time limit so that a hang fails instead of hanging CI, and checks the exit
status, that the message is printed once (one line starting "nami: ") and
names what failed, and what was or was not left on disk.

    fault_cases.py CASE RANKS NAMI DECK WORKDIR MPIEXEC [MPI FLAGS...]
    fault_cases.py --exec-with-file-limit BYTES PROGRAM [ARGS...]

The second form is the launcher of a "full disk" without root: it sets
RLIMIT_FSIZE, under which a write past BYTES fails with EFBIG (SIGXFSZ
ignored), and runs PROGRAM. A symlink to /dev/full (ENOSPC on every write)
stands in for a file on a full disk.
"""
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree

import h5py

HANG_SECONDS = 120  # a run that takes longer has hung
PROMPT_SECONDS = 60  # a failure must end the job within this (JobFailure waits 5 s for the other ranks)
# The dam break with snapshots at steps 0, 20, 40, ... and checkpoints every 20 steps.
STEPPED = ["--set", "Time/Fixed Time Step=0.0002", "--set", "Output/Snapshot Interval=0.004",
           "--set", "Output/Checkpoint Interval=20"]


class Case:
    def __init__(self, ranks, nami, deck, work, mpiexec, flags):
        self.ranks, self.nami, self.deck, self.work = ranks, nami, deck, work
        self.mpiexec, self.flags = mpiexec, flags

    def launch(self, args, prefix=()):
        return [self.mpiexec, "-np", str(self.ranks), *self.flags, *prefix, self.nami, *args]

    def run(self, cmd, label):
        """Runs cmd in the work directory; returns (status, output, seconds)."""
        start = time.monotonic()
        proc = subprocess.Popen(cmd, cwd=self.work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                start_new_session=True)
        try:
            output, _ = proc.communicate(timeout=HANG_SECONDS)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            output, _ = proc.communicate()
            print(output)
            fail(f"{label}: still running after {HANG_SECONDS} s (a hang): {' '.join(cmd)}")
        seconds = time.monotonic() - start
        with open(os.path.join(self.work, label + ".log"), "w") as log:
            log.write(output)
        print(f"--- {label}: status {proc.returncode} after {seconds:.1f} s")
        print("\n".join(line for line in output.splitlines() if line.startswith("nami")))
        return proc.returncode, output, seconds

    def expect_failure(self, cmd, label, status, patterns):
        got, output, seconds = self.run(cmd, label)
        if got != status:
            fail(f"{label}: exit status {got}, expected {status}")
        if seconds > PROMPT_SECONDS:
            fail(f"{label}: took {seconds:.0f} s to fail, more than {PROMPT_SECONDS} s")
        messages = [line for line in output.splitlines() if line.startswith("nami: ")]
        if len(messages) != 1:
            fail(f"{label}: the message is printed {len(messages)} times, expected once")
        for pattern in patterns:
            if pattern not in output:
                fail(f"{label}: the output lacks '{pattern}'")
        return output

    def path(self, *parts):
        return os.path.join(self.work, *parts)


def fail(message):
    sys.exit("FAIL: " + message)


def entries(directory):
    return sorted(os.listdir(directory)) if os.path.isdir(directory) else []


def require_whole_lines(directory):
    """Every CSV ends with a line break and every row has the header's columns."""
    for name in entries(directory):
        if not name.endswith(".csv") or os.path.islink(os.path.join(directory, name)):
            continue
        with open(os.path.join(directory, name)) as f:
            text = f.read()
        if text and not text.endswith("\n"):
            fail(f"{name} ends in the middle of a line")
        lines = text.splitlines()
        columns = lines[0].count(",")
        for k, line in enumerate(lines[1:], 2):
            if line.count(",") != columns:
                fail(f"{name} line {k} has {line.count(',') + 1} columns, the header {columns + 1}")


def checkpoint_step(path):
    with h5py.File(path, "r") as h:
        return int(h.attrs["step"])


def indexed_snapshots(path):
    """The snapshot files the XDMF index lists (it must parse)."""
    root = ElementTree.parse(path).getroot()
    return [grid.get("Name") for grid in root.iter("Grid") if grid.get("Name", "").startswith("snapshot_")]


# --- the cases -----------------------------------------------------------------

def output_under_file(c):
    """Output/Directory below a regular file: refused before anything is built."""
    open(c.path("afile"), "w").close()
    c.expect_failure(c.launch([c.deck, "--set", "Output/Directory=afile/run"]), "run", 2,
                     ["'Nami/Output/Directory' = 'afile/run'", "'afile' exists and is not a directory", "accepted:"])
    if entries(c.work) != ["afile", "run.log"] or os.path.getsize(c.path("afile")) != 0:
        fail(f"something was written: {entries(c.work)}")


def output_not_writable(c):
    """A directory without write permission (root may write anywhere: the
    test is skipped, status 77, when run as root)."""
    if os.geteuid() == 0:
        print("SKIP: root writes into any directory")
        sys.exit(77)
    os.makedirs(c.path("locked"))
    os.chmod(c.path("locked"), 0o555)
    c.expect_failure(c.launch([c.deck, "--set", "Output/Directory=locked/run"]), "run", 2,
                     ["'Nami/Output/Directory' = 'locked/run'", "cannot write in 'locked'", "accepted:"])
    if entries(c.path("locked")):
        fail(f"something was written: {entries(c.path('locked'))}")


def output_uncreatable(c):
    """A directory nobody can create (in /proc): refused, on every rank, exit 2."""
    c.expect_failure(c.launch([c.deck, "--set", "Output/Directory=/proc/nami_cannot_create/run"]), "run", 2,
                     ["'Nami/Output/Directory' = '/proc/nami_cannot_create/run'", "accepted:"])


def csv_full_at_start(c):
    """A probe series whose file is on a full disk (/dev/full) from its header on."""
    os.makedirs(c.path("out"))
    os.symlink("/dev/full", c.path("out", "water_levels.csv"))
    c.expect_failure(c.launch([c.deck, "--set", "Output/Directory=out"]), "run", 1,
                     ['cannot write to "out/water_levels.csv"', "No space left on device"])
    require_whole_lines(c.path("out"))


def csv_full_mid_run(c):
    """The disk fills while the series grow: the run stops at the first
    failed row, every file ends on a whole line."""
    limit = 20000
    prefix = [sys.executable, os.path.abspath(__file__), "--exec-with-file-limit", str(limit)]
    c.expect_failure(c.launch([c.deck, "--set", "Output/Directory=out", "--set", "Output/Snapshot Interval=0",
                               "--set", "Time/Maximum Steps=400"], prefix), "run", 1,
                     ["probe series: cannot write to \"out/", "File too large"])
    require_whole_lines(c.path("out"))
    sizes = {n: os.path.getsize(c.path("out", n)) for n in entries(c.path("out")) if n.endswith(".csv")}
    if max(sizes.values()) < limit // 2 or max(sizes.values()) > limit:
        fail(f"the series did not grow to the limit of {limit} bytes: {sizes}")


def snapshot_full(c):
    """The snapshot at step 40 cannot be written: the run stops with its path;
    the index still lists the snapshots before it, the checkpoint of step 20
    is whole and the run restarts from it."""
    os.makedirs(c.path("out"))
    os.symlink("/dev/full", c.path("out", "snapshot_0000040.h5"))
    c.expect_failure(c.launch([c.deck, "--set", "Output/Directory=out", *STEPPED, "--set", "Time/Maximum Steps=60"]),
                     "run", 1, ['snapshot "out/snapshot_0000040.h5" not written'])
    listed = indexed_snapshots(c.path("out", "snapshot.xmf"))
    if listed != ["snapshot_0000000", "snapshot_0000020"]:
        fail(f"the XDMF index lists {listed}, expected the snapshots of steps 0 and 20")
    if checkpoint_step(c.path("out", "checkpoint.h5")) != 20:
        fail("the checkpoint is not the one of step 20")
    require_whole_lines(c.path("out"))
    os.remove(c.path("out", "snapshot_0000040.h5"))
    status, _, _ = c.run(c.launch([c.deck, "--set", "Output/Directory=out", *STEPPED, "--set", "Time/Maximum Steps=20",
                                   "--restart", "out/checkpoint.h5"]), "restart")
    if status != 0:
        fail(f"the restart from the kept checkpoint exited with {status}")
    listed = indexed_snapshots(c.path("out", "snapshot.xmf"))
    if listed != ["snapshot_0000000", "snapshot_0000020", "snapshot_0000040"]:
        fail(f"after the restart the XDMF index lists {listed}")


def checkpoint_full(c):
    """The checkpoint of step 40 cannot be written: the one of step 20 stays."""
    status, _, _ = c.run(c.launch([c.deck, "--set", "Output/Directory=out", *STEPPED,
                                   "--set", "Time/Maximum Steps=20"]), "first")
    if status != 0:
        fail(f"the first run exited with {status}")
    os.symlink("/dev/full", c.path("out", "checkpoint.h5.tmp"))
    c.expect_failure(c.launch([c.deck, "--set", "Output/Directory=out", *STEPPED, "--set", "Time/Maximum Steps=20",
                               "--restart", "out/checkpoint.h5"]), "restart", 1,
                     ['checkpoint "out/checkpoint.h5" not written (the previous one is kept)'])
    if checkpoint_step(c.path("out", "checkpoint.h5")) != 20:
        fail("the checkpoint of step 20 was lost")
    if not os.path.islink(c.path("out", "checkpoint.h5.tmp")):
        fail("the failed temporary checkpoint was not left as it was")


def memory_too_large(c):
    """1.8e9 particles: refused at once with the estimate, nothing written."""
    c.expect_failure(c.launch([c.deck, "--set", "Scene/Particle Spacing=1e-5", "--set", "Output/Directory=out"]),
                     "run", 2, ["1800000000 fluid", "GiB per rank", "'Nami/Scene/Particle Spacing'",
                                "'Nami/Run/Memory Limit'", "accepted:"])
    if entries(c.work) != ["run.log"]:
        fail(f"something was written: {entries(c.work)}")


def memory_limit(c):
    """Run/Memory Limit below the run's footprint."""
    c.expect_failure(c.launch([c.deck, "--set", "Run/Memory Limit=0.001", "--set", "Output/Directory=out"]), "run", 2,
                     ["more than 'Nami/Run/Memory Limit' = 0.001 GiB per rank", "accepted:"])
    if os.path.exists(c.path("out")):
        fail("the output directory was created")


def dry_run(c):
    """--dry-run prints the particles by kind and the memory per rank, writes nothing."""
    status, output, _ = c.run(c.launch([c.deck, "--dry-run", "--set", "Output/Directory=out"]), "run")
    if status != 0:
        fail(f"--dry-run exited with {status}")
    for pattern in ["particles: 4343 particles (3200 fluid, 381 wall, 762 dummy)", f"on {c.ranks} rank(s)",
                    "memory per rank: about", "nothing was built or written"]:
        if pattern not in output:
            fail(f"--dry-run output lacks '{pattern}'")
    if entries(c.work) != ["run.log"]:
        fail(f"--dry-run wrote {entries(c.work)}")


def dry_run_too_large(c):
    """--dry-run of a deck too large prints the estimate, then refuses it."""
    output = c.expect_failure(c.launch([c.deck, "--dry-run", "--set", "Scene/Particle Spacing=1e-5"]), "run", 2,
                              ["particles: 1800843018 particles (1800000000 fluid", "memory per rank: about",
                               "'Nami/Run/Memory Limit'"])
    if output.index("memory per rank: about") > output.index("nami: input error"):
        fail("the estimate is not printed before the refusal")


def memory_estimate_tracks_run(c):
    """The estimate's bytes per particle against a real run's peak above
    start-up (summary.json), at 1.2e5 particles where the fixed costs are
    small: within 30 % (the calibration in MemoryEstimate.cpp: model 570,
    measured 638, 11 % under)."""
    fine = ["--set", "Scene/Particle Spacing=0.00125", "--set", "Output/Snapshot Interval=0", "--set",
            "Output/Directory=out", "--set", "Time/Maximum Steps=10"]
    status, output, _ = c.run(c.launch([c.deck, "--dry-run", *fine]), "dry_run")
    if status != 0:
        fail(f"--dry-run exited with {status}")
    line = next(l for l in output.splitlines() if "memory per rank: about" in l)
    estimate = float(line.split("(")[1].split(" bytes/particle")[0])
    status, _, _ = c.run(c.launch([c.deck, *fine]), "run")
    if status != 0:
        fail(f"the run exited with {status}")
    with open(c.path("out", "summary.json")) as f:
        measured = json.load(f)["peak bytes per particle above start-up"]
    print(f"estimate {estimate:.0f} bytes/particle, measured {measured:.0f}")
    if not 0.7 * measured <= estimate <= 1.3 * measured:
        fail(f"the estimate {estimate:.0f} bytes/particle is not within 30 % of the measured {measured:.0f}")


def restart_setup(c):
    status, _, _ = c.run(c.launch([c.deck, "--set", "Output/Directory=a", *STEPPED, "--set", "Time/Maximum Steps=20"]),
                         "first")
    if status != 0:
        fail(f"the run writing the checkpoint exited with {status}")


def restart_other_deck(c):
    """A checkpoint of the dam break given to the hydrostatic deck."""
    restart_setup(c)
    other = os.path.join(os.path.dirname(c.deck), "hydrostatic_2d.xml")
    c.expect_failure(c.launch([other, "--set", "Output/Directory=b", "--restart", "a/checkpoint.h5"]), "restart", 2,
                     ["--restart 'a/checkpoint.h5' was written by a run of another deck",
                      "'Nami/Scene/Tank/Inner Upper Corner' is {1.61,0.6} in the checkpoint, {0.6,0.45} in this deck",
                      "accepted: a checkpoint of this deck"])
    if os.path.exists(c.path("b")):
        fail("the refused restart created its output directory")


def restart_other_spacing_kernel(c):
    """The same deck at another resolution and with another kernel."""
    restart_setup(c)
    c.expect_failure(c.launch([c.deck, "--set", "Output/Directory=b", "--set", "Scene/Particle Spacing=0.01",
                               "--set", "Kernel/Type=Quintic Spline", "--restart", "a/checkpoint.h5"]), "restart", 2,
                     ["the particle spacing is 0.0075 in the checkpoint, 0.01 in this deck",
                      "the kernel is Wendland C2 in the checkpoint, Quintic Spline in this deck",
                      "the smoothing length is 0.01125 in the checkpoint, 0.015 in this deck",
                      "'Nami/Scene/Particle Spacing' is 0.0075 in the checkpoint, 0.01 in this deck"])


def restart_unreadable(c):
    """A missing file, a directory and a file that is no checkpoint: exit 2 each."""
    os.makedirs(c.path("a"))
    with open(c.path("a", "notes.h5"), "w") as f:
        f.write("not HDF5\n")
    for label, target, pattern in [("missing", "missing.h5", "--restart 'missing.h5': no such file"),
                                   ("directory", "a", "--restart 'a': is a directory"),
                                   ("not_checkpoint", "a/notes.h5", 'checkpoint "a/notes.h5": cannot open')]:
        c.expect_failure(c.launch([c.deck, "--set", "Output/Directory=b", "--restart", target]), label, 2,
                         [pattern, "accepted: a checkpoint.h5"])
    if os.path.exists(c.path("b")):
        fail("a refused restart created its output directory")


def one_rank_fails(c):
    """Only the last rank fails (its working directory lacks the deck) while
    the others go on to a collective call: MPI_Abort ends the job."""
    for d in ("with", "without"):
        os.makedirs(c.path(d))
    shutil.copy(c.deck, c.path("with", "deck.xml"))
    cmd = [c.mpiexec, *c.flags, "-np", str(c.ranks - 1), "-wdir", c.path("with"), c.nami, "deck.xml", ":",
           "-np", "1", "-wdir", c.path("without"), c.nami, "deck.xml"]
    c.expect_failure(cmd, "run", 2, [f"nami: rank {c.ranks - 1}: input error", "input file 'deck.xml': cannot open it",
                                     "MPI_Abort ends the job"])


CASES = {f.__name__: f for f in (
    output_under_file, output_not_writable, output_uncreatable, csv_full_at_start, csv_full_mid_run, snapshot_full,
    checkpoint_full, memory_too_large, memory_limit, dry_run, dry_run_too_large, memory_estimate_tracks_run,
    restart_other_deck, restart_other_spacing_kernel, restart_unreadable, one_rank_fails)}


def main():
    if sys.argv[1] == "--exec-with-file-limit":
        limit = int(sys.argv[2])
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
        os.execv(sys.argv[3], sys.argv[3:])
    name, ranks, nami, deck, work, mpiexec = sys.argv[1:7]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    CASES[name](Case(int(ranks), nami, deck, work, mpiexec, sys.argv[7:]))
    print(f"PASS: {name} on {ranks} ranks")


if __name__ == "__main__":
    main()
