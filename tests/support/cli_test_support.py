"""Shared parts of the CLI test scripts (tests/tools/*): a batch killed at random points and
resumed until it completes, and the ending (remove or keep the scratch directory, report the
collected failures as the script's exit code).

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
    from cli_test_support import cleanup, kill_and_resume, report
"""
import shutil
import signal
import subprocess


def kill_and_resume(cmd, kills, t_ref, rng, on_kill=None):
    """Runs `cmd` (a batch command with its --out), SIGKILLs it `kills` times at random points in
    [0.05, 1.1 t_ref] s (t_ref: the uninterrupted batch's duration, so that early kills before the
    first run ends and late ones during the summary both happen), restarting with --resume, then lets
    the last attempt finish. `on_kill()` runs after each kill (e.g. to count the runs recorded so far).
    Returns (kill points [s], invocations, the last attempt's exit code, its stderr)."""
    kill_points, attempts = [], 0
    while True:
        attempts += 1
        proc = subprocess.Popen(cmd + (["--resume"] if attempts > 1 else []),
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        if len(kill_points) < kills:
            delay = rng.uniform(0.05, 1.1 * t_ref)
            try:
                proc.wait(timeout=delay)
            except subprocess.TimeoutExpired:
                proc.send_signal(signal.SIGKILL)
                proc.wait()
                kill_points.append(delay)
                if on_kill:
                    on_kill()
                continue
        else:
            proc.wait()
        return kill_points, attempts, proc.returncode, proc.stderr.read().decode()


def cleanup(tmp, keep):
    """Keeps `tmp` (and says where) when `keep`, else removes it."""
    if keep:
        print("kept", tmp)
    else:
        shutil.rmtree(tmp, ignore_errors=True)


def report(fails, ok_message):
    """Prints the failures, or `ok_message` when there are none; returns the exit code."""
    if fails:
        print("%d FAILURES:\n  " % len(fails) + "\n  ".join(fails))
        return 1
    print(ok_message)
    return 0
