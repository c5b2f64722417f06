"""evaluate() gives the numbers of `asip evaluate --json`; plan(), simulate() and evaluate()
release the GIL, and flights run in two threads at once equal the same flights run alone."""
import json
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import asip


def test_evaluate_plan_equals_the_cli(cli, tmp_path, small_scene, small_plan):
    small_scene.save(tmp_path / "s.json")
    small_plan.save(tmp_path / "p.json")
    cli_metrics = json.loads(cli("evaluate", tmp_path / "s.json", tmp_path / "p.json",
                                 "--json").stdout)
    m = asip.evaluate(small_scene, small_plan)
    assert isinstance(m, asip.PlanMetrics)
    assert m.to_dict() == cli_metrics
    assert m.coverage == cli_metrics["coverage"] and 0 < m.coverage <= 1
    assert m.length_m == cli_metrics["length_m"]
    assert m.n_viewpoints == small_plan.n_viewpoints
    assert m.gsd.median_mm == cli_metrics["gsd"]["median_mm"]
    # The plan's own figure, computed while planning, is the evaluator's.
    assert m.coverage == small_plan.coverage
    # A file path in place of the object.
    assert asip.evaluate(small_scene, str(tmp_path / "p.json")).to_dict() == cli_metrics


def test_evaluate_with_a_camera_equals_the_cli(cli, tmp_path, small_scene, small_plan):
    camera = {"hfov_deg": 40, "range_max_m": 3.0}
    (tmp_path / "cam.json").write_text(json.dumps(camera))
    small_scene.save(tmp_path / "s.json")
    small_plan.save(tmp_path / "p.json")
    cli_metrics = json.loads(cli("evaluate", tmp_path / "s.json", tmp_path / "p.json", "--json",
                                 "--camera", tmp_path / "cam.json", "--gsd-mm", 2).stdout)
    m = asip.evaluate(small_scene, small_plan, camera, gsd_mm=2)
    assert m.to_dict() == cli_metrics
    assert m.camera["hfov_deg"] == 40
    assert m.coverage < asip.evaluate(small_scene, small_plan).coverage


def test_evaluate_run_equals_the_cli(cli, tmp_path, small_scene, short_run):
    small_scene.save(tmp_path / "s.json")
    short_run.save(tmp_path / "r.json")
    cli_metrics = json.loads(cli("evaluate", tmp_path / "s.json", tmp_path / "r.json",
                                 "--json").stdout)
    m = asip.evaluate(small_scene, short_run)
    assert isinstance(m, asip.RunMetrics)
    assert m.to_dict() == cli_metrics
    assert m.duration_s == cli_metrics["duration_s"]


def fly(scene, plan, seed):
    run = asip.simulate(scene, plan, {"max_viewpoints": 2, "lidar_noise_std_m": 0.02,
                                      "noise_seed": seed})
    run.omit_timings()
    return run


def test_two_flights_in_two_threads_equal_the_flights_alone(small_scene, small_plan):
    alone = [fly(small_scene, small_plan, seed) for seed in (1, 2)]
    with ThreadPoolExecutor(max_workers=2) as pool:
        together = list(pool.map(lambda seed: fly(small_scene, small_plan, seed), (1, 2)))
    for a, b in zip(alone, together):
        assert np.array_equal(a.trajectory, b.trajectory)
        assert a.metrics == b.metrics
    # The two seeds are two different flights, so each thread kept its own.
    assert not np.array_equal(alone[0].trajectory, alone[1].trajectory)


def test_two_plans_in_two_threads_equal_the_plans_alone(small_scene):
    configs = [{"asip": {"viewpoints": {"standoff_m": s}}} for s in (1.5, 2.5)]
    alone = [asip.plan(small_scene, config=c) for c in configs]
    with ThreadPoolExecutor(max_workers=2) as pool:
        together = list(pool.map(lambda c: asip.plan(small_scene, config=c), configs))
    for a, b in zip(alone, together):
        assert np.array_equal(a.viewpoints, b.viewpoints)
        assert a.coverage == b.coverage


@pytest.mark.parametrize("call", ["plan", "simulate", "evaluate"])
def test_the_gil_is_released_while_computing(small_scene, small_plan, call):
    """With the interpreter's switch interval far longer than the call, the main thread runs
    during the call only if the call releases the GIL: a worker that holds it from setting
    `started` to setting `done` leaves the main thread nothing to count."""
    work = {
        "plan": lambda: asip.plan(small_scene),
        "simulate": lambda: asip.simulate(small_scene, small_plan, {"max_viewpoints": 2}),
        "evaluate": lambda: asip.evaluate(small_scene, small_plan),
    }[call]
    state = {"done": False, "seen_running": 0}
    started = threading.Event()

    def worker():
        started.set()
        work()
        state["done"] = True

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        thread = threading.Thread(target=worker)
        thread.start()
        started.wait()
        while not state["done"]:
            state["seen_running"] += 1
            time.sleep(0.001)  # gives the GIL back, so the worker can finish
        thread.join()
    finally:
        sys.setswitchinterval(interval)
    assert state["seen_running"] > 0
