"""Shared ending of the CLI test scripts (tests/tools/*): remove (or keep) the scratch directory
and report the collected failures as the script's exit code.

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
    from cli_test_support import cleanup, report
"""
import shutil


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
