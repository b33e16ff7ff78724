"""Bad input raises myospace.InputError carrying the file and line."""
import os
import re

import pytest

import myospace


def write(path, text):
    with open(path, "w") as f:
        f.write(text)
    return path


def arm_scenario(source_root, workdir, name, body):
    model = os.path.join(source_root, "data", "models", "planar_arm.xml")
    return write(os.path.join(workdir, name + ".xml"),
                 f'<?xml version="1.0"?>\n<scenario name="{name}" version="1">\n  <model file="{model}"/>\n{body}\n</scenario>\n')


def test_bad_number_in_scenario(source_root, workdir):
    path = arm_scenario(source_root, workdir, "bad_time", '  <time start="0" end="one"/>')
    with pytest.raises(myospace.InputError) as info:
        myospace.load_scenario(path)
    e = info.value
    assert e.file == path and e.line == 4
    assert str(e).startswith(f"{path}:4: ")
    assert "one" in e.message and not e.message.startswith(path)
    assert isinstance(e, ValueError)


def test_unknown_coordinate_named_at_its_line(source_root, workdir):
    """Found when the scenario meets the model (Simulation), at the scenario's line."""
    path = arm_scenario(source_root, workdir, "unknown_coordinate",
                        '  <time end="0.1"/>\n  <initial_state><coordinate name="knee" value="0.1"/></initial_state>')
    with pytest.raises(myospace.InputError) as info:
        myospace.run(path)
    assert info.value.file == path and info.value.line == 5
    assert "knee" in info.value.message


def test_bad_model_file(workdir):
    path = write(os.path.join(workdir, "bad_model.xml"),
                 '<?xml version="1.0"?>\n<myospace_model version="1" name="x">\n  <bodies>\n'
                 '    <body name="b" mass="heavy"/>\n  </bodies>\n</myospace_model>\n')
    with pytest.raises(myospace.InputError) as info:
        myospace.load_model(path)
    assert info.value.file == path and info.value.line == 4
    assert "heavy" in str(info.value)


def test_missing_model_named_at_the_scenario_line(workdir):
    path = write(os.path.join(workdir, "missing_model.xml"),
                 '<scenario name="m" version="1">\n\n  <model file="nothing_here.xml"/>\n  <time end="0.1"/>\n</scenario>\n')
    scenario = myospace.load_scenario(path)
    with pytest.raises(myospace.InputError) as info:
        myospace.run(scenario)
    assert info.value.file == path and info.value.line == 3
    assert "nothing_here.xml" in info.value.message


def test_missing_file_has_no_line(workdir):
    path = os.path.join(workdir, "absent.xml")
    with pytest.raises(myospace.InputError, match=re.escape("absent.xml")) as info:
        myospace.load_scenario(path)
    assert info.value.line is None


def test_moment_arm_arguments(source_root):
    model = myospace.load_model(os.path.join(source_root, "data", "models", "planar_arm.xml"))
    with pytest.raises(myospace.InputError, match="no coordinate of that name"):
        model.moment_arms("knee")
    with pytest.raises(myospace.InputError, match="outside the range"):
        model.moment_arms("elbow", at={"shoulder": 100.0})
    with pytest.raises(myospace.InputError, match="points must be"):
        model.moment_arms("elbow", points=1)
    with pytest.raises(TypeError):
        myospace.load_model(42)
