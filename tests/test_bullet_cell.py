"""The pybullet Franka cell (tests/cell/bullet_cell.py) through DDS, rclpy clients only, one
loopback namespace per case (tests/interop/scenario_bullet_cell.py says what each checks); and
the cell's sans-IO gripper and goal rules on their own."""
import json
import os
import subprocess
import sys

import pytest
from conftest import ROOT, twinloop_bin

CASES = ["trajectory", "invalid", "action", "gripper", "cabinet", "cameras"]


@pytest.mark.parametrize("case", CASES)
def test_bullet_cell(scenario, case):
    out = scenario("scenario_bullet_cell.py", case, timeout=120, binary=False)
    assert f"OK bullet_cell {case}" in out, out


def test_twin_deployment_in_the_bullet_cell(tmp_path):
    """assets/launch/twin.yaml against the Bullet cell, as the README's measurement runs it
    (`twinloop eval --judge /cell`), two expert episodes: the loop runs, the cell's JTC accepts
    every command, nothing halts, a grasp holds, the real drawer moves and the twin's is
    compared with it.
    The success rate is the measurement's figure, not asserted here."""
    summary = tmp_path / "eval.json"
    env = dict(os.environ, CELL_LOG=str(tmp_path / "cell.log"), TWINLOOP_VENV=sys.prefix)
    cmd = ["bash", str(ROOT / "tests/netns.sh"), str(ROOT / "tests/cell/with_cell.sh"), "--",
           twinloop_bin(), "eval", "--policy", "expert", "--split", "heldout_intra", "--episodes", "2",
           "--launch", "assets/launch/twin.yaml", "--judge", "/cell", "--cell-reset", "/cell/reset",
           "--episode-timeout-s", "30", "--json", str(summary), "--log", str(tmp_path / "nodes.log")]
    r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    cell_log = (tmp_path / "cell.log").read_text() if (tmp_path / "cell.log").exists() else ""
    context = f"{r.stdout[-3000:]}\n{r.stderr[-3000:]}\ncell:\n{cell_log[-3000:]}"
    assert r.returncode == 0, context
    eps = json.loads(summary.read_text())["episodes"]
    assert len(eps) == 2 and all(e["outcome"] in ("success", "timeout") for e in eps), context
    assert all(not e["halts"] for e in eps), context
    assert all(e["state_error"] is not None for e in eps), context
    # The grasp is friction only, so a pull may slip (the measurement counts that); the real
    # drawer moving at all shows the commands acted on the world.
    assert max(e["max_progress"] for e in eps) > 0.01, context
    rejected = [l for l in cell_log.splitlines() if "Rejected" in l or "trajectory" in l and "[ERROR]" in l]
    assert not rejected, context
    assert "Gripper Grasping succeeded" in cell_log, context


# The sans-IO rules the cell applies (tests/cell/franka_gripper.py, tests/cell/jtc_goal.py).
from types import SimpleNamespace as NS  # noqa: E402

from cell import franka_gripper as fg  # noqa: E402
from cell import jtc_goal as jg  # noqa: E402


def settle(hand, width, t0, seconds=0.3, dt=0.01):
    """Feeds a constant measured width until the hand replies (or `seconds` pass)."""
    done, t = None, t0
    while done is None and t < t0 + seconds:
        t += dt
        done = hand.update(t, width)
    return done, t


@pytest.mark.parametrize("d, ok", [(0.0249, False), (0.0251, True), (0.0349, True), (0.0351, False), (0.0, False)])
def test_grasp_epsilon_rule(d, ok):
    hand = fg.FrankaHand()
    cmd, why = hand.grasp(0.03, 0.1, 20.0, 0.005, 0.005, 0.0)
    assert not why and hand.drive() == (0.0, 0.1, 20.0)  # closes with the grasp force until stopped
    done, _ = settle(hand, d, 0.0)
    assert done is cmd and cmd.outcome == fg.Outcome(ok) and hand.is_grasped == ok


def test_gripper_commands_preempt_and_fail():
    hand = fg.FrankaHand()
    slow, _ = hand.move(0.0, 0.02, 0.0)
    bad, why = hand.move(0.1, 0.1, 0.1)
    assert bad.outcome == fg.Outcome(False, fg.FAILED) and "outside [0, 0.08]" in why
    assert slow.outcome is None and hand.active is slow  # an invalid command leaves the running one alone
    grasp, _ = hand.grasp(0.02, 0.1, 30.0, 0.005, 0.005, 0.2)
    assert slow.outcome == fg.Outcome(False, fg.ABORTED) and hand.active is grasp
    assert hand.stop() == fg.Outcome(True) and grasp.outcome == fg.Outcome(False, fg.ABORTED)
    assert hand.grasp(0.02, 0.1, 71.0, 0.005, 0.005, 0.3)[0].outcome.error == fg.FAILED  # beyond 70 N


def test_gripper_command_mapping():
    hand = fg.FrankaHand(width=0.04)
    out = hand.gripper_command(0.05, 10.0, 0.0)
    assert out.immediate and not out.succeed and not out.reached_goal and out.position == 0.0 and "out of range" in out.log
    same = hand.gripper_command(0.02 + 2e-5, 10.0, 0.0)
    assert same.immediate and same.succeed and same.reached_goal and same.position == 0.04
    opening = hand.gripper_command(0.03, 10.0, 0.0).command
    assert (opening.kind, opening.width, opening.speed) == ("move", 0.06, fg.DEFAULT_SPEED_M_S)
    hand.width = 0.06
    closing = hand.gripper_command(0.01, 15.0, 0.0).command
    assert (closing.kind, closing.width, closing.force, closing.epsilon_inner, closing.epsilon_outer) == ("grasp", 0.02, 15.0, 0.005, 0.005)


def test_goal_tolerances_resolve():
    arm = [f"j{i}" for i in range(7)]
    d = jg.default_tolerances(7)
    tol = lambda **kw: NS(**{"name": "j2", "position": 0.0, "velocity": 0.0, "acceleration": 0.0, **kw})  # noqa: E731
    goal = lambda path=(), goal=(), gt=(0, 0): NS(path_tolerance=list(path), goal_tolerance=list(goal), goal_time_tolerance=NS(sec=gt[0], nanosec=gt[1]))  # noqa: E731
    t, err = jg.goal_tolerances(d, goal(goal=[tol(position=0.01, velocity=-1.0)], gt=(1, 500_000_000)), arm)
    assert not err and t.goal_time == 1.5 and t.goal[2].position == 0.01 and t.goal[2].velocity == 0.0 and t.goal[1].velocity == 0.01
    t, err = jg.goal_tolerances(d, goal(path=[tol(position=-2.0)]), arm)
    assert t is d and err == "joint 'j2' specified in goal.path_tolerance has a invalid position tolerance. Using default tolerances."
    t, err = jg.goal_tolerances(d, goal(goal=[tol(name="x")]), arm)
    assert t is d and "joint 'x' specified in goal.goal_tolerance does not exist" in err


def test_goal_supervisor():
    s = jg.GoalSupervisor(jg.default_tolerances(1))
    assert s.accept("g1", s.defaults) is None and s.accept("g2", s.defaults) == "g1"  # the caller aborts g1 (preempted)
    moving = s.step(0, 0, 1_000_000_000, [0.3], [0.5], True)
    assert moving.result is None  # no path tolerance by default
    late = s.step(1_100_000_000, 0, 1_000_000_000, [0.3], [0.02], False)
    assert late.result is None  # outside the goal's velocity tolerance: waits (goal_time 0)
    done = s.step(1_200_000_000, 0, 1_000_000_000, [0.3], [0.005], False)
    assert done.result == (jg.SUCCESSFUL, "Goal successfully reached!") and done.goal == "g2" and done.hold == "last"
    s = jg.GoalSupervisor(jg.default_tolerances(1, goal_time=0.1, goal=0.01))
    s.accept("g", s.tol)
    assert s.step(1_050_000_000, 0, 1_000_000_000, [0.02], [0.0], False).result is None
    v = s.step(1_150_000_000, 0, 1_000_000_000, [0.02], [0.0], False)
    assert v.result == (jg.GOAL_TOLERANCE_VIOLATED, "Aborted due to goal_time_tolerance exceeding by 0.150000 seconds") and v.hold == "current"
    s = jg.GoalSupervisor(jg.default_tolerances(1, trajectory=0.05))
    s.accept("g", s.tol)
    v = s.step(500_000_000, 0, 1_000_000_000, [0.06], [0.0], False)
    assert v.result == (jg.PATH_TOLERANCE_VIOLATED, "Aborted due to path tolerance violation")
    s.new_trajectory()  # a topic trajectory without a goal: a violation holds position
    v = s.step(500_000_000, 0, 1_000_000_000, [0.06], [0.0], False)
    assert v.result is None and v.hold == "current" and v.level == "error"
    s.accept("g", s.tol)
    assert s.cancel("other") is False and s.cancel("g") is True and s.goal is None and s.holding
