"""One run of a case for the scripts that run many (ensemble.py, critical.py)."""
import os
import subprocess


def run_case(cli, case, out, options):
    """Runs CASE into OUT on one OpenMP thread (the callers run two side by
    side), resumed where OUT holds a checkpoint; the run's messages go to
    OUT/log.txt. Returns the exit code."""
    os.makedirs(out, exist_ok=True)
    cmd = [cli, "run", case, "--out", out, "--quiet", *options]
    if os.path.exists(os.path.join(out, "checkpoint.h5")):
        cmd.append("--resume")
    with open(os.path.join(out, "log.txt"), "a") as log:
        return subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ, OMP_NUM_THREADS="1"))
