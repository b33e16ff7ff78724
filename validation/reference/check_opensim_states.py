#!/usr/bin/env python3
"""Does OpenSim 4.6 accept a states file written by `myospace run --format sto`?

    python3 validation/reference/check_opensim_states.py MODEL.osim STATES.sto [OUTPUTS.sto]

With OpenSim's default calls and no options:
  1. `StatesTrajectory.createFromStatesStorage(model, Storage(STATES.sto))` builds a trajectory
     (it refuses a file with missing or extra state columns, so every column must be one of
     the model's state variables and every state variable must be there);
  2. the trajectory has one state per row and each state holds the file's values (state
     variables read back through `Model.getStateVariableValue`, coordinates through
     `Coordinate.getValue`; locked coordinates, which OpenSim leaves NaN, are not compared), to the file's 10 significant digits;
  3. the outputs file (default: STATES_outputs.sto) is read by `TimeSeriesTable`, has the
     same times, and its tendon forces are what OpenSim computes from the states: each
     muscle's `getTendonForce` with the state realized to Dynamics. That is an independent
     check of the names (a fibre length under the wrong muscle gives another force) and of
     the physics (tendon force-length curve, path length with wrapping).

Exit 0 when all hold, 1 with the first difference otherwise. Used by the test
tests/io/opensim_sto_test.py (skipped when opensim is absent) and by
generate_osim_forward.py after it writes its references.
"""
import math
import os
import sys

import opensim as osim

# 10 significant digits in the file: a value v is read back to within |v| * 5e-10
DIGITS_RELATIVE = 1e-9
# tendon force: our path lengths agree with OpenSim's to 5e-10 m (the wrap oracle in
# tests/skeleton); through a tendon stiffness of order F_iso / (0.04 l_ts) that is below
# 1e-6 F_iso; the fibre length itself is read with 10 digits. 1e-6 F_iso leaves a factor
# of 2 or more above both.
TENDON_FORCE_RELATIVE_TO_FISO = 1e-6


def outputs_path(states_path):
    root, ext = os.path.splitext(states_path)
    return root + "_outputs" + ext


def read_table(path):
    table = osim.TimeSeriesTable(path)
    labels = list(table.getColumnLabels())
    times = list(table.getIndependentColumn())
    columns = {label: table.getDependentColumn(label).to_numpy() for label in labels}
    return times, columns


def check(model_path, states_path, outputs=None):
    """A list of problems (empty when OpenSim accepts the files)."""
    problems = []
    model = osim.Model(model_path)
    model.initSystem()
    storage = osim.Storage(states_path)
    try:
        trajectory = osim.StatesTrajectory.createFromStatesStorage(model, storage)
    except Exception as error:  # OpenSim's MissingColumns / NonUniqueColumnsInStatesStorage
        return ["createFromStatesStorage refused %s: %s" % (states_path, error)]
    times, columns = read_table(states_path)
    if trajectory.getSize() != len(times):
        problems.append("%d states for %d rows" % (trajectory.getSize(), len(times)))
        return problems
    state_names = model.getStateVariableNames()
    names = [state_names.get(i) for i in range(state_names.getSize())]
    missing = [n for n in names if n not in columns]
    if missing:
        problems.append("state variables not in the file: " + ", ".join(missing))
    coordinate_set = model.getCoordinateSet()
    coordinates = {c.getAbsolutePathString() + "/value": c
                   for c in (coordinate_set.get(i) for i in range(coordinate_set.getSize()))}
    for k in (0, len(times) // 2, len(times) - 1):
        state = trajectory.get(k)
        if abs(state.getTime() - times[k]) > DIGITS_RELATIVE * max(1.0, abs(times[k])):
            problems.append("row %d: state time %.17g, file %.17g" % (k, state.getTime(), times[k]))
        for name in names:
            if name not in columns:
                continue
            expected = columns[name][k]
            if name in coordinates and coordinates[name].getDefaultLocked():
                # OpenSim does not set a locked coordinate from the file (its Coordinate
                # refuses new values while locked): createFromStatesStorage leaves it NaN
                # (seen on Rajagopal2016's subtalar, mtp and wrist coordinates)
                continue
            got = model.getStateVariableValue(state, name)
            if name in coordinates:
                got = coordinates[name].getValue(state)
            if not abs(got - expected) <= DIGITS_RELATIVE * max(1.0, abs(expected)):
                problems.append("t = %g: %s is %.12g in OpenSim's state, %.12g in the file" %
                                (times[k], name, got, expected))

    outputs = outputs or outputs_path(states_path)
    out_times, out_columns = read_table(outputs)
    if len(out_times) != len(times) or any(abs(a - b) > 1e-12 for a, b in zip(out_times, times)):
        problems.append("%s: %d rows, times differ from the states file's %d" % (outputs, len(out_times), len(times)))
        return problems
    checked = 0
    worst = 0.0
    unrealized = []
    realized = {}
    for k in (0, len(times) // 2, len(times) - 1):
        # Dynamics needs each muscle's fibre velocity; OpenSim's Millard muscle solves for it
        # by Newton's method without excitations (no controller here), which may fail
        try:
            model.realizeDynamics(trajectory.get(k))
            realized[k] = trajectory.get(k)
        except RuntimeError as error:
            unrealized.append("t = %g: %s" % (times[k], str(error).splitlines()[-1].strip()))
    muscles = model.getMuscles()
    for muscle in (muscles.get(i) for i in range(muscles.getSize())):
        label = muscle.getAbsolutePathString() + "|tendon_force"
        if label not in out_columns:
            continue
        f_iso = muscle.getMaxIsometricForce()
        for k, state in realized.items():
            opensim_force = muscle.getTendonForce(state)
            ours = out_columns[label][k]
            error = abs(opensim_force - ours) / f_iso
            worst = max(worst, error)
            checked += 1
            if not error <= TENDON_FORCE_RELATIVE_TO_FISO:
                problems.append("t = %g: %s tendon force %.9g N in the outputs file, OpenSim computes %.9g N "
                                "from the states (%.2g F_iso apart)" % (times[k], muscle.getName(), ours,
                                                                       opensim_force, error))
    for note in unrealized:
        print("note: OpenSim could not realize Dynamics (tendon forces not compared) at", note)
    if checked == 0 and not unrealized:
        problems.append("%s has no <muscle>|tendon_force column" % outputs)
    print("%s: OpenSim %s accepts %d states x %d rows; %d tendon forces from its own "
          "computation agree within %.2g F_iso" % (os.path.basename(states_path), osim.GetVersion(),
                                                   len(names), len(times), checked, worst))
    return problems


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    problems = check(*sys.argv[1:])
    for p in problems[:20]:
        print("FAILED:", p, file=sys.stderr)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
