"""Arrays come out as read-only numpy views of the results (no copies), of the documented
shapes and dtypes, holding the same numbers as the files."""
import json

import numpy as np
import pytest

import asip


def is_view_of(array, owner):
    return array.base is owner or (array.base is not None and array.base.base is owner)


def test_plan_arrays(tmp_path, small_plan):
    vp = small_plan.viewpoints
    n = small_plan.n_viewpoints
    assert n > 0
    assert vp.shape == (n, 4) and vp.dtype == np.float64
    assert small_plan.viewpoint_ids.shape == (n,) and small_plan.viewpoint_ids.dtype == np.int32
    assert small_plan.viewpoint_clusters.dtype == np.int32
    assert small_plan.viewpoint_pitch.shape == (n,)
    path = small_plan.path
    assert path.ndim == 2 and path.shape[1] == 3 and path.dtype == np.float64
    for a in (vp, path, small_plan.viewpoint_ids):
        assert is_view_of(a, small_plan)
        assert not a.flags.writeable
        with pytest.raises(ValueError):
            a[0] = 0
    # The numbers of the file.
    small_plan.save(tmp_path / "p.json")
    data = json.loads((tmp_path / "p.json").read_text())
    assert (vp == np.array([[*v["p"], v["yaw"]] for v in data["viewpoints"]])).all()
    assert (path == np.array(data["path"])).all()
    assert small_plan.clusters == [c["viewpoints"] for c in data["clusters"]]
    # Length of the path as the metric states it.
    assert np.isclose(np.linalg.norm(np.diff(path, axis=0), axis=1).sum(),
                      small_plan.length_m)


def test_run_arrays(short_run):
    traj = short_run.trajectory
    assert traj.ndim == 2 and traj.shape[1] == 8 and traj.dtype == np.float64
    assert traj.shape[0] > 10
    assert is_view_of(traj, short_run) and not traj.flags.writeable
    assert (np.diff(traj[:, 0]) > 0).all()  # time increases
    assert np.isclose(traj[-1, 0] - traj[0, 0], short_run.duration_s, atol=0.2)
    visits = short_run.visits
    assert visits.shape == (short_run.visit_viewpoints.shape[0], 2)
    assert visits.dtype == np.float64 and short_run.visit_viewpoints.dtype == np.int32
    assert 0 < visits.shape[0] <= 3


def test_scene_arrays():
    scene = asip.generate(1, seed=3, obstacles=2, scale=0.25)
    assert scene.boundary.shape == (4, 2) and scene.boundary.dtype == np.float64
    assert is_view_of(scene.boundary, scene)
    assert scene.obstacles.shape == (2, 2, 3)
    assert (scene.obstacles[:, 0] <= scene.obstacles[:, 1]).all()  # min corner below max
    assert scene.start.shape == (3,)
    assert all(w["points"].shape[1] == 2 for w in scene.walls)
    assert json.loads(scene.to_json())["boundary"] == scene.boundary.tolist()


def test_a_view_outlives_its_name():
    """The array keeps the plan it views alive."""
    vp = asip.plan(asip.generate(1, seed=3, scale=0.25)).viewpoints
    import gc
    gc.collect()
    assert np.isfinite(vp).all() and vp.shape[1] == 4


def test_empty_results_have_the_shapes():
    plan = asip.Plan()
    assert plan.viewpoints.shape == (0, 4) and plan.path.shape == (0, 3)
    assert asip.Run().trajectory.shape == (0, 8)


def test_numpy_values_in_options(small_scene):
    a = asip.plan(small_scene, config={"cell_size_m": np.float64(0.2),
                                       "asip": {"seed": np.int64(2)}})
    b = asip.plan(small_scene, config={"cell_size_m": 0.2, "asip": {"seed": 2}})
    assert (a.viewpoints == b.viewpoints).all()
    assert a.settings["cell_size_m"] == 0.2
