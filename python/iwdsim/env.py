"""A Gymnasium-shaped environment over iwdsim.Session (docs/python.md, "The environment").

VehicleEnv has the methods and attributes of a gymnasium.Env — reset(seed) -> (obs, info),
step(action) -> (obs, reward, terminated, truncated, info), observation_space, action_space —
without needing Gymnasium (Debian 12 does not ship it). Observations and actions are NumPy
arrays whose entries are named by OBSERVATION and ACTION.
"""

import math

import numpy as np

from ._api import load_scenario, Session

#: The observation's entries, in order (units in the names): body velocities, yaw rate, heading
#: and position in the route frame, distance along the route, and the road under the vehicle.
OBSERVATION = ("vx_mps", "vy_mps", "yaw_rate_radps", "yaw_rad", "x_m", "y_m", "distance_m",
               "road_curvature_per_m", "road_grade", "road_mu")
#: The action's entries, in order: core::DriverInput by its names.
ACTION = ("motor_command", "steer_wheel_rad", "brake")


class Box:
    """A box of float64 vectors (the shape of gymnasium.spaces.Box): low, high, shape, dtype,
    the entries' names, contains(x) and sample() from the space's own generator."""

    def __init__(self, low, high, names, seed=None):
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        self.shape = self.low.shape
        self.dtype = np.float64
        self.names = tuple(names)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed):
        self._rng = np.random.default_rng(seed)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self):
        lo = np.where(np.isfinite(self.low), self.low, -1.0)
        hi = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(lo, hi)

    def __repr__(self):
        return "Box(%s, %s, %s)" % (self.low.tolist(), self.high.tolist(), self.shape)


class _Agent:
    """The session's driver is the agent, whose actions step() passes: the scenario's driver is
    not built (an automatic driver would measure its handling map at every reset)."""

    def input(self, obs):
        raise RuntimeError("VehicleEnv steps its session with the agent's actions only")


class VehicleEnv:
    """The scenario's vehicle on its route, driven by the agent's actions.

    VehicleEnv(scenario_path, overrides=None, frames_per_step=10, max_steps=None):
    each step holds the action for `frames_per_step` frames of the scenario. reset(seed) loads
    the scenario again with that route seed (a generated route: a new road each seed).

    Reward: the distance travelled along the route over the step [m], less 1 per second of the
    step spent with the centre of mass more than one lane (3.5 m) from the route's start line
    sideways (|y_m| in the route frame; on a straight road the lateral offset).
    terminated: a stop rule of the scenario ended the run (info["stop_reason"]).
    truncated: max_steps steps were taken (never when max_steps is None).
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario, overrides=None, frames_per_step=10, max_steps=None):
        if frames_per_step < 1:
            raise ValueError("frames_per_step: found %r; allowed a whole number >= 1"
                             % (frames_per_step,))
        self._path = scenario
        self._overrides = dict(overrides or {})
        self.frames_per_step = int(frames_per_step)
        self.max_steps = max_steps
        inf = math.inf
        self.observation_space = Box([-inf] * len(OBSERVATION), [inf] * len(OBSERVATION),
                                     OBSERVATION)
        self.action_space = Box([-1.0, -20.0, 0.0], [1.0, 20.0, 1.0], ACTION)
        self.session = None
        self._steps = 0

    @staticmethod
    def _vector(o):
        s, r = o["state"], o["route"]
        return np.array([s["vx_mps"], s["vy_mps"], s["yaw_rate_radps"], s["yaw_rad"], s["x_m"],
                         s["y_m"], s["distance_m"], r["curvature_per_m"], r["grade"], r["mu"]],
                        dtype=np.float64)

    def _info(self):
        s = self.session
        return {"t_s": s.time_s, "frames": s.frames, "stop_reason": s.stop_reason}

    def reset(self, seed=None, options=None):
        """A new session: (observation, info). `seed` is the route's seed (and the action
        space's sampler's)."""
        scenario = load_scenario(self._path, overrides=self._overrides, seed=seed)
        self.session = Session(scenario, driver=_Agent())
        self._steps = 0
        if seed is not None:
            self.action_space.seed(seed)
        return self._vector(self.session.observation), self._info()

    def step(self, action):
        """Holds `action` (clipped into action_space) for frames_per_step frames: (observation,
        reward, terminated, truncated, info)."""
        if self.session is None:
            raise RuntimeError("VehicleEnv.step before reset()")
        if self.session.done:
            raise RuntimeError("VehicleEnv.step after the episode ended: call reset()")
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(3), self.action_space.low,
                    self.action_space.high)
        if not np.all(np.isfinite(a)):
            raise ValueError("action: found %r; allowed finite numbers" % (action,))
        s = self.session
        s0 = s.observation["state"]["distance_m"]
        off_s = 0.0
        for _ in range(self.frames_per_step):
            if s.done:
                break
            s.step(motor_command=float(a[0]), steer_wheel_rad=float(a[1]), brake=float(a[2]))
            o = s.observation
            if abs(o["state"]["y_m"]) > 3.5:
                off_s += o["frame_s"]
        o = s.observation
        self._steps += 1
        reward = o["state"]["distance_m"] - s0 - off_s
        terminated = s.done
        truncated = (not terminated and self.max_steps is not None
                     and self._steps >= self.max_steps)
        return self._vector(o), float(reward), bool(terminated), bool(truncated), self._info()

    def close(self):
        self.session = None
