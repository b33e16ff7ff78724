#!/usr/bin/env python3
"""OpenSim 4.6 reads the states file of `myospace run --format sto` with its default calls.

    opensim_sto_test.py MYOSPACE_CLI

Runs validation/scenarios/arm26_constant_excitation.xml (Arm26: six Thelen muscles with an
elastic tendon, so activation and fibre-length states, and wrapping) for 0.1 s into a .sto
pair in a fresh temporary directory, then validation/reference/check_opensim_states.py on it
under a Python that has opensim: this one, $MYOSPACE_OPENSIM_PYTHON, or /opt/osimvenv (the
venv the reference scripts use). Without opensim the test is skipped (exit 77, with a
message saying how to enable it); without ../shared/ it is skipped too, and fails under
CI=true.
"""
import os
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
MODEL = os.path.join(ROOT, "..", "shared", "models", "opensim", "Arm26", "arm26.osim")
SCENARIO = os.path.join(ROOT, "validation", "scenarios", "arm26_constant_excitation.xml")
CHECK = os.path.join(ROOT, "validation", "reference", "check_opensim_states.py")


def opensim_python():
    candidates = [sys.executable, os.environ.get("MYOSPACE_OPENSIM_PYTHON", ""), "/opt/osimvenv/bin/python"]
    for python in candidates:
        if python and os.path.exists(python) and subprocess.call(
                [python, "-c", "import opensim"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) == 0:
            return python
    return None


def main():
    cli = sys.argv[1]
    if not os.path.exists(MODEL):
        message = "../shared/ is absent (%s)" % MODEL
        if os.environ.get("CI") == "true":
            sys.exit("FAILED: " + message + " under CI=true")
        print("SKIPPED:", message)
        sys.exit(SKIP)
    python = opensim_python()
    if python is None:
        print("SKIPPED: no Python with opensim (pip install opensim==4.6 into /opt/osimvenv, "
              "or set MYOSPACE_OPENSIM_PYTHON)")
        sys.exit(SKIP)
    scratch = tempfile.mkdtemp(prefix="myospace-sto-")
    try:
        # the scenario shortened to 0.1 s (its model path made absolute)
        with open(SCENARIO) as f:
            text = f.read()
        text = text.replace('file="../../../shared/models/opensim/Arm26/arm26.osim"', 'file="%s"' % MODEL)
        text = text.replace('end="1"', 'end="0.1"')
        scenario = os.path.join(scratch, "arm26.xml")
        with open(scenario, "w") as f:
            f.write(text)
        states = os.path.join(scratch, "arm26.sto")
        subprocess.check_call([cli, "run", scenario, "-o", states, "--quiet"])
        for path in (states, os.path.join(scratch, "arm26_outputs.sto")):
            if not os.path.exists(path):
                sys.exit("FAILED: myospace run did not write " + path)
        sys.exit(subprocess.call([python, CHECK, MODEL, states]))
    finally:
        shutil.rmtree(scratch)


if __name__ == "__main__":
    main()
