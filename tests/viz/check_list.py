"""What the reader test scripts share: an output folder made fresh, checks
that are listed as they fail, and the exit status they add up to."""
import os
import shutil
import sys

failures = []


def fresh_folder(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def finish():
    if failures:
        sys.exit(1)
    print("ok")
