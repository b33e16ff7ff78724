"""Models from Python: inspection, moment arms equal to `myospace inspect --moment-arms`,
conversion equal to `myospace convert`."""
import os
import warnings

import numpy as np
import pytest

import myospace
from conftest import run_cli, shared_path


def planar_arm(source_root):
    return os.path.join(source_root, "data", "models", "planar_arm.xml")


def moment_arm_csv_text(arms):
    """As the CLI prints it (an ostream at precision 10: %.10g)."""
    lines = [",".join(arms.header)]
    for row in arms.to_numpy():
        lines.append(",".join("%.10g" % v for v in row))
    return "\n".join(lines) + "\n"


def test_inspect(source_root):
    model = myospace.load_model(planar_arm(source_root))
    assert model.file == planar_arm(source_root)
    assert len(model.bodies) == len(model.body_names) > 0
    assert [c.name for c in model.coordinates] == model.coordinate_names
    assert "elbow" in model.coordinate_names
    elbow = model.coordinates[model.coordinate_names.index("elbow")]
    assert elbow.motion == "rotational" and elbow.range[0] < elbow.range[1]
    assert elbow.source.line > 0
    assert "m3_elbow_flexor" in model.muscle_names
    muscle = model.muscles[model.muscle_names.index("m3_elbow_flexor")]
    assert muscle.max_isometric_force > 0 and muscle.optimal_fiber_length > 0
    assert muscle.family in ("thelen2003", "millard2012", "degroote_fregly2016", "schutte1993")
    assert model.bodies[0].mass_center.shape == (3,)
    assert model.to_xml().startswith("<?xml")


@pytest.mark.parametrize("coordinate,extra", [("elbow", []), ("shoulder", ["--points", "7"])])
def test_moment_arms_equal_cli(source_root, cli, workdir, coordinate, extra):
    out = os.path.join(workdir, coordinate + ".csv")
    run_cli(cli, "inspect", planar_arm(source_root), "--moment-arms", coordinate, *extra, "-o", out)
    model = myospace.load_model(planar_arm(source_root))
    points = int(extra[1]) if extra else 0
    arms = model.moment_arms(coordinate, points=points)
    assert isinstance(arms.moment_arms, np.ndarray)
    assert arms.moment_arms.shape == arms.lengths.shape == (len(arms.values), len(arms.muscles))
    assert len(arms.muscles) > 0
    with open(out) as f:
        assert moment_arm_csv_text(arms) == f.read()


def test_moment_arms_with_at_equal_cli(source_root, cli, workdir):
    out = os.path.join(workdir, "at.csv")
    run_cli(cli, "inspect", planar_arm(source_root), "--moment-arms", "elbow", "--at", "shoulder=0.5", "-o", out)
    arms = myospace.load_model(planar_arm(source_root)).moment_arms("elbow", at={"shoulder": 0.5})
    with open(out) as f:
        assert moment_arm_csv_text(arms) == f.read()


def test_osim_moment_arms_equal_cli(source_root, cli, workdir):
    osim = shared_path(source_root, "models/opensim/Arm26/arm26.osim")
    out = os.path.join(workdir, "arm26.csv")
    run_cli(cli, "inspect", osim, "--moment-arms", "r_elbow_flex", "--points", "13", "-o", out)
    model = myospace.load_model(osim)
    assert model.file == osim
    arms = model.moment_arms("r_elbow_flex", points=13)
    with open(out) as f:
        assert moment_arm_csv_text(arms) == f.read()


def test_convert_equals_cli(source_root, cli, workdir):
    osim = shared_path(source_root, "models/opensim/Arm26/arm26.osim")
    out = os.path.join(workdir, "arm26.xml")
    run_cli(cli, "convert", osim, "-o", out)
    xml = myospace.convert(osim)
    with open(out) as f:
        assert xml == f.read()


def test_convert_simm(source_root, cli, workdir):
    jnt = shared_path(source_root, "models/simm/s26/s26.jnt")
    msl = shared_path(source_root, "models/simm/s26/s26.msl")
    out = os.path.join(workdir, "s26.xml")
    # strictly refused (a segment's inertia), with the file and line
    with pytest.raises(myospace.InputError) as info:
        myospace.convert([jnt, msl])
    assert info.value.file == jnt and info.value.line > 0
    run_cli(cli, "convert", jnt, msl, "--lenient", "-o", out)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", myospace.ConversionWarning)
        xml = myospace.convert([msl, jnt], lenient=True)
    assert caught and all(issubclass(w.category, myospace.ConversionWarning) for w in caught)
    with open(out) as f:
        assert xml == f.read()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", myospace.ConversionWarning)
        model = myospace.load_model([jnt, msl], lenient=True)
    assert len(model.muscles) > 0 and model.warnings
