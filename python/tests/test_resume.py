"""Missions that survive an abort, and plans in sorties, from Python: an aborted run resumed
with asip.simulate(..., resume=run) is the whole mission (the command line's file, byte for
byte), and Plan.sorties lists what `asip plan --max-flight-s` split."""
import pytest

import asip


def read(path):
    with open(path, "rb") as f:
        return f.read()


def test_an_aborted_run_resumes_as_the_command_line_does(cli, tmp_path, small_scene, small_plan):
    cut = asip.simulate(small_scene, small_plan, {"abort_at_s": 15})
    assert cut.stop_reason.startswith("mission aborted by the operator at 15.0 s at (")
    assert cut.n_visits < len(small_plan.viewpoint_ids)
    whole = asip.simulate(small_scene, resume=cut)
    assert whole.n_visits + len(whole.unreachable_viewpoints) == len(small_plan.viewpoint_ids)
    assert whole.metrics["resumes"][0]["t"] == cut.trajectory[-1, 0]
    assert whole.coverage >= cut.coverage
    assert "stop_reason" not in whole.metrics

    small_scene.save(tmp_path / "s.json")
    cut.omit_timings()
    cut.save(tmp_path / "cut.json")
    cli("simulate", tmp_path / "s.json", "--resume", tmp_path / "cut.json", "--no-timing",
        "--quiet", "--out", tmp_path / "cli.json")
    again = asip.simulate(small_scene, resume=asip.load_run(tmp_path / "cut.json"))
    again.omit_timings()
    again.save(tmp_path / "py.json")
    assert read(tmp_path / "py.json") == read(tmp_path / "cli.json")


def test_resume_refuses_a_plan_beside_it_and_a_finished_run(small_scene, small_plan, short_run):
    cut = asip.simulate(small_scene, small_plan, {"abort_at_s": 5})
    with pytest.raises(ValueError, match="a resumed run flies the plan inside it"):
        asip.simulate(small_scene, small_plan, resume=cut)
    whole = asip.simulate(small_scene, resume=cut)
    with pytest.raises(ValueError, match="^resume: every viewpoint of its plan was visited "
                       "or skipped: nothing to resume$"):
        asip.simulate(small_scene, resume=whole)


def test_plan_sorties(small_scene):
    single = asip.plan(small_scene)
    assert single.sorties == []
    plan = asip.plan(small_scene, config={"sorties": {"max_flight_s": 60}})
    sorties = plan.sorties
    assert len(sorties) >= 2
    flown = sorted(i for s in sorties for i in s["viewpoints"])
    assert flown == sorted(plan.viewpoint_ids.tolist())
    for k, s in enumerate(sorties):
        assert s["id"] == k
        assert s["flight_time_s"] <= 60 * (1 - 0.2) + 1e-9
        assert s["path"][0] == s["home"] and s["path"][-1] == s["land"]
