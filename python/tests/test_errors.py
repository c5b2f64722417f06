"""Bad input raises OSError (the file system refuses) or ValueError (bad content or options)
with the library's one-line message; a dict of options fails as its file would, with the
argument's name in place of the file's."""
import json

import pytest

import asip


def message(excinfo):
    return str(excinfo.value)


def test_missing_files_raise_oserror(tmp_path):
    with pytest.raises(OSError) as e:
        asip.load_scene(tmp_path / "none.json")
    assert message(e) == f"{tmp_path}/none.json: no such file"
    with pytest.raises(OSError) as e:
        asip.load_plan(tmp_path)
    assert message(e) == f"{tmp_path}: is a directory, not a file"
    with pytest.raises(OSError) as e:
        asip.generate(1, scale=0.25).save(tmp_path / "no" / "s.json")
    assert message(e) == f"{tmp_path}/no/s.json: cannot write: folder {tmp_path}/no does not exist"


def test_bad_files_raise_valueerror(tmp_path, small_plan):
    (tmp_path / "bad.json").write_text('{"format": "asip-scene/1", "wall_height": "tall"}')
    with pytest.raises(ValueError) as e:
        asip.load_scene(tmp_path / "bad.json")
    assert message(e) == f"{tmp_path}/bad.json: wall_height: expected a number, got a string"
    small_plan.save(tmp_path / "p.json")
    with pytest.raises(ValueError) as e:
        asip.load_run(tmp_path / "p.json")
    assert message(e) == f"{tmp_path}/p.json: format: a plan file, expected a run (asip-run/1)"


def test_the_message_is_the_cli_message(cli, tmp_path, small_scene):
    """The same file fails with the same text in Python and on the command line."""
    (tmp_path / "bad.json").write_text('{"format": "asip-scene/1", "wall_height": "tall"}')
    done = cli("plan", tmp_path / "bad.json", "--out", tmp_path / "p.json", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as e:
        asip.load_scene(tmp_path / "bad.json")
    assert done.stderr == f"asip: {message(e)}\n"

    (tmp_path / "cfg.json").write_text(json.dumps({"asip": {"viewpoints": {"standof_m": 2}}}))
    small_scene.save(tmp_path / "s.json")
    done = cli("plan", tmp_path / "s.json", "--config", tmp_path / "cfg.json", "--out",
               tmp_path / "p.json", check=False)
    with pytest.raises(ValueError) as e:
        asip.plan(small_scene, config=str(tmp_path / "cfg.json"))
    assert done.stderr == f"asip: {message(e)}\n"


def test_a_bad_key_names_the_argument(small_scene):
    with pytest.raises(ValueError) as e:
        asip.plan(small_scene, config={"asip": {"viewpoints": {"standof_m": 2}}})
    assert message(e) == ("config: asip.viewpoints.standof_m: unknown key "
                          "(did you mean 'standoff_m'?)")
    with pytest.raises(ValueError) as e:
        asip.plan(small_scene, config={"cell_size_m": 5})
    assert message(e) == "config: cell_size_m: 5 is outside [0.01, 1]"
    with pytest.raises(ValueError) as e:
        asip.plan(small_scene, config={"uav": {"radius_m": "big"}})
    assert message(e) == "config: uav.radius_m: expected a number, got a string"
    with pytest.raises(ValueError) as e:
        asip.simulate(small_scene, None, {"max_viewpoint": 2})
    assert message(e).startswith("sim_config: max_viewpoint: unknown key (did you mean "
                                 "'max_viewpoints'?)")
    with pytest.raises(ValueError) as e:
        asip.evaluate(small_scene, asip.Plan(), camera={"hfov_deg": 179})
    assert message(e) == "camera: hfov_deg: 179 is outside [0.001, 170]"


def test_bad_arguments(small_scene):
    with pytest.raises(ValueError) as e:
        asip.plan(small_scene, "rrt")
    assert message(e) == ("unknown method 'rrt' (one of: asip, asip-paper, flat, fc-style, "
                          "hcpp-style)")
    with pytest.raises(ValueError) as e:
        asip.generate(7)
    assert message(e) == "config: 7 is not one of 1..5"
    with pytest.raises(TypeError) as e:
        asip.plan(small_scene, config={"asip": {"seed": {1, 2}}})
    assert message(e) == "config: asip.seed: set is not a JSON value"
    with pytest.raises(TypeError) as e:
        asip.plan(small_scene, config=[1])
    assert message(e) == ("config: expected a dict of options or the path of a JSON file, "
                          "got list")
    with pytest.raises(ValueError) as e:
        asip.evaluate(small_scene, asip.Plan(), gsd_mm=-1)
    assert message(e) == "gsd_mm: -1 is not in [0, 1000]"
    with pytest.raises(AttributeError):
        asip.Plan().no_such_metric
