"""iwdsim.env.VehicleEnv: the shapes of a Gymnasium environment, its reward and its ends."""

import numpy as np
import pytest

from iwdsim.env import ACTION, OBSERVATION, VehicleEnv
from conftest import PAPER


def env(**kw):
    return VehicleEnv(PAPER, overrides={"stop.distance_m": 8}, **kw)


def test_reset_and_step_have_the_gymnasium_shapes():
    e = env(frames_per_step=20)
    obs, info = e.reset(seed=1)
    assert obs.shape == e.observation_space.shape == (len(OBSERVATION),)
    assert e.action_space.shape == (len(ACTION),)
    assert e.observation_space.contains(obs)
    assert info["t_s"] == 0.0
    out = e.step(np.array([1.0, 0.0, 0.0]))
    assert len(out) == 5
    obs2, reward, terminated, truncated, info = out
    assert obs2.shape == obs.shape and obs2.dtype == np.float64
    assert isinstance(reward, float) and isinstance(terminated, bool)
    assert info["frames"] == 20
    # At full throttle from rest the reward is the distance gained: positive, as the state says.
    assert reward == pytest.approx(obs2[OBSERVATION.index("distance_m")] - obs[6])
    assert reward > 0


def test_episode_terminates_at_the_stop_and_truncates_at_max_steps():
    e = env(frames_per_step=50)
    e.reset(seed=1)
    for _ in range(200):
        _, _, terminated, truncated, info = e.step([1.0, 0.0, 0.0])
        assert not truncated
        if terminated:
            break
    assert terminated and info["stop_reason"] == "distance reached"
    with pytest.raises(RuntimeError):
        e.step([0, 0, 0])
    e = env(frames_per_step=5, max_steps=2)
    e.reset()
    assert not e.step([0.5, 0, 0])[3]
    assert e.step([0.5, 0, 0])[3]


def test_same_seed_same_episode_and_actions_clipped():
    def episode(seed):
        e = env(frames_per_step=10)
        obs, _ = e.reset(seed=seed)
        xs = [obs]
        for _ in range(5):
            xs.append(e.step([3.0, 0.0, -1.0])[0])  # clipped to [1, 0, 0]
        return np.array(xs), e.session.last_input

    a, last = episode(4)
    b, _ = episode(4)
    assert np.array_equal(a, b)
    assert last == {"motor_command": 1.0, "steer_wheel_rad": 0.0, "brake": 0.0}
    s = env().action_space
    s.seed(3)
    x = s.sample()
    assert s.contains(x)
