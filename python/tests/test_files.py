"""Files written from Python are the command line's, byte for byte, for the same inputs."""
import json

import pytest

import asip


def read(path):
    with open(path, "rb") as f:
        return f.read()


def test_generate_writes_the_cli_scene(cli, tmp_path):
    cli("generate", "--config", 2, "--seed", 7, "--scale", 0.25, "--obstacles", 2,
        "--out", tmp_path / "cli.json")
    asip.generate(2, 7, 2, scale=0.25).save(tmp_path / "py.json")
    assert read(tmp_path / "py.json") == read(tmp_path / "cli.json")


@pytest.mark.parametrize("method", ["asip", "fc-style"])
def test_plan_writes_the_cli_plan(cli, tmp_path, method):
    config = {"asip": {"viewpoints": {"standoff_m": 2.0}, "seed": 5}, "cell_size_m": 0.2}
    (tmp_path / "cfg.json").write_text(json.dumps(config))
    cli("generate", "--config", 1, "--seed", 3, "--scale", 0.25, "--out", tmp_path / "s.json")
    cli("plan", tmp_path / "s.json", "--method", method, "--config", tmp_path / "cfg.json",
        "--no-timing", "--out", tmp_path / "cli.json")

    scene = asip.load_scene(tmp_path / "s.json")
    plan = asip.plan(scene, method, config)
    assert plan.plan_time_s > 0  # measured until omitted
    plan.omit_timings()
    plan.save(tmp_path / "py.json")
    assert read(tmp_path / "py.json") == read(tmp_path / "cli.json")
    # The path of the config file reads the same options.
    from_file = asip.plan(scene, method, str(tmp_path / "cfg.json"))
    from_file.omit_timings()
    asip.save(from_file, tmp_path / "py2.json")
    assert read(tmp_path / "py2.json") == read(tmp_path / "cli.json")


def test_plan_and_run_round_trip(tmp_path, small_plan, short_run):
    small_plan.save(tmp_path / "p.json")
    back = asip.load(tmp_path / "p.json")
    assert isinstance(back, asip.Plan)
    assert (back.viewpoints == small_plan.viewpoints).all()
    assert back.metrics == small_plan.metrics
    back.save(tmp_path / "p2.json")
    assert read(tmp_path / "p2.json") == read(tmp_path / "p.json")

    short_run.save(tmp_path / "r.json")
    run = asip.load_run(tmp_path / "r.json")
    assert isinstance(asip.load(tmp_path / "r.json"), asip.Run)
    assert (run.trajectory == short_run.trajectory).all()
    assert run.metrics == short_run.metrics
    assert (run.plan.viewpoints == small_plan.viewpoints).all()


def test_simulate_writes_the_cli_run(cli, tmp_path, small_scene, small_plan):
    small_scene.save(tmp_path / "s.json")
    small_plan.save(tmp_path / "p.json")
    sim = {"max_viewpoints": 2, "lidar_noise_std_m": 0.01, "noise_seed": 4}
    (tmp_path / "sim.json").write_text(json.dumps(sim))
    cli("simulate", tmp_path / "s.json", "--plan", tmp_path / "p.json", "--sim-config",
        tmp_path / "sim.json", "--no-timing", "--quiet", "--out", tmp_path / "cli.json")
    run = asip.simulate(small_scene, asip.load_plan(tmp_path / "p.json"), sim)
    run.omit_timings()
    run.save(tmp_path / "py.json")
    assert read(tmp_path / "py.json") == read(tmp_path / "cli.json")
