"""A run from Python equals the command line's CSV, and the trajectory's arrays, names,
DataFrame, progress callback and statistics."""
import os
import time

import numpy as np
import pytest

import myospace
from conftest import run_cli


def scenario_path(source_root, name="arm_feedforward"):
    return os.path.join(source_root, "data", "scenarios", name + ".xml")


def csv_text_of(trajectory):
    """The trajectory as the CSV writer prints it (%.10g, lib/io/trajectory.cpp)."""
    lines = [",".join(trajectory.header)]
    for t, row in zip(trajectory.times, trajectory.values):
        lines.append(",".join(["%.10g" % t] + ["%.10g" % v for v in row]))
    return "\n".join(lines) + "\n"


def test_run_equals_cli_csv(source_root, cli, workdir):
    """Compared as text: every number of the Python run, printed as the CSV writer prints
    it (%.10g), is the CLI's, and the header is the CLI's."""
    out = os.path.join(workdir, "cli.csv")
    started = time.perf_counter()
    run_cli(cli, "run", scenario_path(source_root), "-o", out, "-q")
    cli_seconds = time.perf_counter() - started
    started = time.perf_counter()
    trajectory = myospace.run(scenario_path(source_root))
    py_seconds = time.perf_counter() - started
    with open(out) as f:
        cli_text = f.read()
    assert trajectory.complete
    assert csv_text_of(trajectory) == cli_text
    # and numerically: the CSV's numbers parsed back differ from the doubles by at most
    # the rounding of 10 significant digits
    parsed = np.loadtxt(out, delimiter=",", skiprows=1)
    table = trajectory.to_numpy()
    assert parsed.shape == table.shape
    scale = np.maximum(np.abs(table), 1e-300)
    worst = float(np.max(np.abs(parsed - table) / scale))
    assert worst <= 5e-10
    print(f"\narm_feedforward: {table.shape[0]} rows x {table.shape[1]} columns identical to the CLI's CSV as text;"
          f" worst relative difference to the parsed CSV {worst:.2e}; CLI {cli_seconds:.2f} s (process),"
          f" Python {py_seconds:.2f} s")


def test_trajectory_arrays_and_names(source_root):
    scenario = myospace.load_scenario(scenario_path(source_root))
    assert scenario.name == "arm_feedforward"
    assert scenario.end_time == 1.0 and scenario.output_rate == 200
    assert scenario.file.endswith("arm_feedforward.xml")
    model = myospace.scenario_model(scenario)
    simulation = myospace.Simulation(model, scenario)
    calls = []
    trajectory = simulation.run(progress=lambda t, t_end, wall: calls.append((t, t_end, wall)))
    assert len(trajectory) == 201
    assert trajectory.header[0] == "time" and trajectory.header[1:] == trajectory.columns
    assert trajectory.values.shape == (201, len(trajectory.columns))
    assert trajectory.times[0] == 0.0 and trajectory.times[-1] == 1.0
    assert not trajectory.values.flags.writeable
    elbow = trajectory["elbow.q"]
    assert np.array_equal(elbow, trajectory.values[:, trajectory.columns.index("elbow.q")])
    assert np.array_equal(trajectory["time"], trajectory.times)
    with pytest.raises(KeyError, match="no column \"nothing.q\""):
        trajectory["nothing.q"]
    # the progress callback: once per row, simulated time increasing to the end
    assert len(calls) >= 200 and calls[-1][0] == pytest.approx(1.0) and calls[-1][1] == 1.0
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]))
    stats = simulation.statistics
    assert stats["steps"] > 0 and stats["rhs_evaluations"] > 0 and "steps" in stats["summary"]
    with pytest.raises(RuntimeError, match="has run already"):
        simulation.run()


def test_dataframe(source_root):
    pandas = pytest.importorskip("pandas")
    trajectory = myospace.run(scenario_path(source_root))
    frame = trajectory.to_dataframe()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == trajectory.header
    assert frame.shape == (len(trajectory), len(trajectory.header))
    assert np.array_equal(frame["elbow.q"].to_numpy(), trajectory["elbow.q"])


def test_write_equals_cli(source_root, cli, workdir):
    """Trajectory.write() is the CLI's writer: the same file."""
    out_cli, out_py = os.path.join(workdir, "cli.csv"), os.path.join(workdir, "py.csv")
    run_cli(cli, "run", scenario_path(source_root), "-o", out_cli, "-q")
    myospace.run(scenario_path(source_root)).write(out_py)
    with open(out_cli) as a, open(out_py) as b:
        assert a.read() == b.read()


def test_progress_exception_stops_the_run(source_root):
    class Stop(Exception):
        pass

    def progress(t, t_end, wall):
        if t > 0.1:
            raise Stop("enough")

    with pytest.raises(Stop, match="enough"):
        myospace.run(scenario_path(source_root), progress=progress)


def test_numerical_failure_keeps_the_rows(source_root, workdir):
    """As the CLI's too_much_work case: CV_TOO_MUCH_WORK after the restart at 0.2 s."""
    model = os.path.join(source_root, "data", "models", "planar_arm.xml")
    path = os.path.join(workdir, "too_much_work.xml")
    with open(path, "w") as f:
        f.write(f"""<scenario name="too_much_work" version="1">
  <model file="{model}"/>
  <time end="0.5"/>
  <integrator max_steps="60" max_step="0.001"/>
  <output rate="100"/>
  <excitations default="0.3"><step muscle="m1_shoulder_flexor" time="0.2" before="0.3" after="1"/></excitations>
</scenario>
""")
    with pytest.raises(myospace.SimulationError, match="CV_TOO_MUCH_WORK") as info:
        myospace.run(path)
    partial = info.value.trajectory
    assert partial is not None and not partial.complete
    assert "CV_TOO_MUCH_WORK" in partial.failure
    assert 2 < len(partial) < 51
    assert np.all(np.isfinite(partial.values))
