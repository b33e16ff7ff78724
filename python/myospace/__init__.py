"""myospace: muscle-driven simulation of human motion, from Python.

    import myospace
    model = myospace.load_model("data/models/planar_arm.xml")      # .xml, .osim, .jnt [+ .msl]
    arms = model.moment_arms("elbow")                               # NumPy arrays
    scenario = myospace.load_scenario("data/scenarios/arm_feedforward.xml")
    trajectory = myospace.run(scenario)                             # the scenario's own model
    elbow = trajectory["elbow.q"]
    frame = trajectory.to_dataframe()                               # with pandas

Errors: myospace.InputError (file, line, message) for bad input;
myospace.SimulationError (trajectory: the rows up to the failure) for a run that stops
early. See docs/python.md.
"""
import os as _os
import warnings as _warnings

from ._errors import ConversionWarning, InputError, SimulationError
from . import _myospace
from ._myospace import Body, Coordinate, MomentArms, Model, Muscle, Scenario, Simulation, SourceLocation, Trajectory

__all__ = [
    "load_model", "load_scenario", "scenario_model", "run", "convert", "Model", "Scenario", "Simulation", "Trajectory",
    "MomentArms", "Body", "Coordinate", "Muscle", "SourceLocation", "InputError", "SimulationError",
    "ConversionWarning",
]
__version__ = "@PROJECT_VERSION@"


def _files(files, what):
    """One path or a sequence of paths (str or os.PathLike) as a list of str."""
    if isinstance(files, (str, bytes, _os.PathLike)):
        files = [files]
    try:
        result = [_os.fsdecode(_os.fspath(f)) for f in files]
    except TypeError:
        raise TypeError(f"{what}: expected a path or a list of paths, got {files!r}") from None
    if not result:
        raise InputError(f"{what}: no model file given")
    return result


def _warn(report_warnings):
    for w in report_warnings:
        _warnings.warn(w, ConversionWarning, stacklevel=3)


def load_model(files, *, lenient=False, ignore_wrapping=False):
    """Reads a model: a native .xml, an OpenSim .osim, or a SIMM .jnt with an optional
    .msl (a path or a list of paths). With lenient=True what cannot be represented is
    left out and listed in Model.warnings (and warned as ConversionWarning); with
    ignore_wrapping=True muscle paths are straight lines through their points.
    Raises InputError naming file and line."""
    model = _myospace._load_model(_files(files, "load_model"), lenient, ignore_wrapping)
    _warn(model.warnings)
    return model


def load_scenario(path):
    """Reads a scenario (docs/scenario-format.md); paths in it are relative to its file.
    Raises InputError naming file and line."""
    return _myospace._load_scenario(_os.fsdecode(_os.fspath(path)))


def scenario_model(scenario, *, ignore_wrapping=False):
    """The model a scenario names, loaded (converted in memory when not native) as
    `myospace run` loads it."""
    model = _myospace._scenario_model(scenario, ignore_wrapping)
    _warn(model.warnings)
    return model


def run(scenario, model=None, *, progress=None, ignore_wrapping=False):
    """Runs a scenario (a Scenario or a path to one) and returns its Trajectory.

    model: the Model to run it on (default: the model the scenario names, loaded as
    `myospace run` does). progress: called as progress(t, t_end, wall_seconds) after each
    output row (with the GIL; an exception from it stops the run and propagates). The run
    itself releases the GIL, so runs in several threads proceed in parallel.
    Raises InputError for a scenario the model does not fit, SimulationError (with the
    rows up to the failure in .trajectory) when the run stops early."""
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    if model is None:
        model = scenario_model(scenario, ignore_wrapping=ignore_wrapping)
    return Simulation(model, scenario).run(progress)


def convert(files, *, lenient=False, ignore_wrapping=False):
    """Converts an OpenSim .osim or a SIMM .jnt (+ .msl) model (or reads a native .xml) and
    returns it as native XML text, what `myospace convert` writes. Warnings of a lenient
    conversion are issued as ConversionWarning."""
    xml, report_warnings, _notes = _myospace._convert(_files(files, "convert"), lenient, ignore_wrapping)
    _warn(report_warnings)
    return xml


# ---- pure-Python conveniences on the compiled classes


def _moment_arms(self, coordinate, *, points=0, at=None):
    """Lengths and moment arms of every muscle crossing `coordinate` over its range, as
    `myospace inspect --moment-arms COORD [--points N] [--at c=v ...]`: points=0 takes
    1 degree (or 1 mm) steps, at least 11; `at` holds other coordinates at given values
    (a dict name -> rad or m), the others stay at their defaults. Returns MomentArms
    (values, muscles, lengths, moment_arms as NumPy arrays)."""
    return self._moment_arms(coordinate, int(points), dict(at or {}))


def _moment_arms_header(self):
    """The CSV header of `inspect --moment-arms`: the coordinate, then M.length and
    M.moment_arm for every muscle M."""
    header = [self.coordinate]
    for m in self.muscles:
        header += [f"{m}.length", f"{m}.moment_arm"]
    return header


def _moment_arms_to_numpy(self):
    """The table of `inspect --moment-arms` as one array, columns as header."""
    import numpy as np
    table = np.empty((len(self.values), 1 + 2 * len(self.muscles)))
    table[:, 0] = self.values
    table[:, 1::2] = self.lengths
    table[:, 2::2] = self.moment_arms
    return table


def _require_pandas(what):
    try:
        import pandas
    except ImportError:
        raise ImportError(f"{what} needs pandas (apt-get install python3-pandas)") from None
    return pandas


def _moment_arms_to_dataframe(self):
    """The table as a pandas DataFrame (needs pandas)."""
    pandas = _require_pandas("MomentArms.to_dataframe()")
    return pandas.DataFrame(_moment_arms_to_numpy(self), columns=_moment_arms_header(self))


def _trajectory_column(self, name):
    """One column by name ("time" too) as a NumPy array (read-only view)."""
    if name == "time":
        return self.times
    try:
        index = self.columns.index(name)
    except ValueError:
        raise KeyError(f"the trajectory has no column \"{name}\"") from None
    return self.values[:, index]


def _trajectory_to_numpy(self):
    """The whole table as one array (rows, 1 + len(columns)), time first (header order)."""
    import numpy as np
    return np.column_stack([self.times, self.values]) if len(self) else np.empty((0, 1 + len(self.columns)))


def _trajectory_to_dataframe(self):
    """The table as a pandas DataFrame, columns as header (time first; needs pandas)."""
    pandas = _require_pandas("Trajectory.to_dataframe()")
    return pandas.DataFrame(_trajectory_to_numpy(self), columns=self.header)


def _trajectory_repr(self):
    state = "complete" if self.complete else "incomplete: " + self.failure
    return f"<Trajectory {len(self)} rows x {len(self.columns)} columns, {state}>"


Model.moment_arms = _moment_arms
MomentArms.header = property(_moment_arms_header)
MomentArms.to_numpy = _moment_arms_to_numpy
MomentArms.to_dataframe = _moment_arms_to_dataframe
Trajectory.column = _trajectory_column
Trajectory.__getitem__ = _trajectory_column
Trajectory.to_numpy = _trajectory_to_numpy
Trajectory.to_dataframe = _trajectory_to_dataframe
Trajectory.__repr__ = _trajectory_repr
