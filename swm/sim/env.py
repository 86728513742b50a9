"""Tabletop pushing environment on MuJoCo (docs/definitions.md#environment, state layout: docs/definitions.md#labels)."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from swm.errors import PipelineError
from swm.sim.scene import scene_xml
from swm.state import Layout, pusher_target


class LayoutError(PipelineError):
    """Box placement by rejection sampling ran out of tries."""


def yaw_from_quat(quat: np.ndarray) -> np.ndarray:
    """Yaw of quaternions (w, x, y, z) along the last axis."""
    w, x, y, z = np.moveaxis(quat, -1, 0)
    return np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def tilt_from_quat(quat: np.ndarray) -> np.ndarray:
    """The angle (rad) between a body's z axis and the world's, of quaternions (w, x, y, z)
    along the last axis: 0 for a box flat on the table. Where it is large, the yaw above is
    not the box's heading."""
    _, x, y, _ = np.moveaxis(quat, -1, 0)
    return np.arccos(np.clip(1.0 - 2.0 * (x * x + y * y), -1.0, 1.0))


def rotate(quat: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """Rotate vectors by unit quaternions (w, x, y, z), broadcasting over leading axes."""
    w, u = quat[..., :1], quat[..., 1:]
    t = 2.0 * np.cross(u, vec)
    return vec + w * t + np.cross(u, t)


class Tabletop:
    """N boxes on a walled table and a position-controlled pusher sphere.

    Object poses and velocities are read from the free joints' ``qpos``/``qvel``, which
    are current after ``mj_step`` (body frames such as ``xpos`` lag one step behind).
    """

    def __init__(self, n: int, env: dict, layout: dict):
        self.n, self.cfg, self.layout = n, env, layout
        self.model = mujoco.MjModel.from_xml_string(scene_xml(n, env))
        self.data = mujoco.MjData(self.model)
        joints = [self.model.joint(f"box{i}") for i in range(n)]
        self._qadr = np.array([j.qposadr[0] for j in joints])
        self._vadr = np.array([j.dofadr[0] for j in joints])
        self.pusher_qpos = np.array([self.model.joint(f"pusher_{a}").qposadr[0] for a in "xy"])
        self.goal = np.asarray(env["goal"], dtype=float)
        self.limit = env["pusher"]["range"]
        self.steps = 0

    # --- reset and step -------------------------------------------------------------
    def reset(self, rng: np.random.Generator) -> None:
        """Pusher at its start, boxes placed one by one by rejection sampling."""
        mujoco.mj_resetData(self.model, self.data)
        start = np.asarray(self.cfg["pusher"]["start"], dtype=float)
        self.data.qpos[self.pusher_qpos] = start
        self.data.ctrl[:] = start
        for i, (x, y, yaw) in enumerate(self.sample_layout(rng, start)):
            adr = self._qadr[i]
            self.data.qpos[adr : adr + 7] = [x, y, self.cfg["box"]["z"], math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)]
        mujoco.mj_forward(self.model, self.data)
        self.steps = 0

    def sample_layout(self, rng: np.random.Generator, pusher_start: np.ndarray) -> list[tuple[float, float, float]]:
        bound, separation = self.layout["bound"], self.layout["separation"]
        clearance, tries = self.layout["clearance"], self.layout["max_tries"]
        placed: list[tuple[float, float, float]] = []
        for i in range(self.n):
            for _ in range(tries):
                x, y = rng.uniform(-bound, bound, size=2)
                yaw = rng.uniform(-math.pi, math.pi)
                near_start = math.hypot(x - pusher_start[0], y - pusher_start[1]) < clearance
                near_goal = math.hypot(x - self.goal[0], y - self.goal[1]) < clearance
                crowded = any(math.hypot(x - px, y - py) <= separation for px, py, _ in placed)
                if not (near_start or near_goal or crowded):
                    placed.append((float(x), float(y), float(yaw)))
                    break
            else:
                raise LayoutError(
                    f"could not place box {i} of {self.n} in {tries} tries "
                    f"(bound {bound}, separation {separation}, clearance {clearance}): "
                    f"loosen config key env.layout.by_count for n={self.n}"
                )
        return placed

    def step(self, action) -> bool:
        """Apply one action (clipped to [-1, 1]^2) for ``substeps`` physics steps; return success."""
        pusher, action = self.data.qpos[self.pusher_qpos], np.asarray(action, dtype=float)
        self.data.ctrl[:] = pusher_target(pusher, action, self.cfg["action_scale"], self.limit)
        mujoco.mj_step(self.model, self.data, nstep=self.cfg["substeps"])
        self.steps += 1
        return self.success()

    # --- observations -----------------------------------------------------------------
    def pusher_xy(self) -> np.ndarray:
        return self.data.qpos[self.pusher_qpos].copy()

    def box_xy(self, i: int) -> np.ndarray:
        adr = self._qadr[i]
        return self.data.qpos[adr : adr + 2].copy()

    def success(self) -> bool:
        adr = self._qadr[0]
        q = self.data.qpos
        return math.hypot(q[adr] - self.goal[0], q[adr + 1] - self.goal[1]) < self.cfg["success_radius"]

    def blew_up(self) -> bool:
        """Whether the simulation has gone unstable since the reset: non-finite positions or
        velocities, or MuJoCo's warning of non-finite or huge accelerations (after which
        MuJoCo resets the physics itself, so the states go on but are no simulation's)."""
        unstable = self.data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number > 0
        return unstable or not (np.isfinite(self.data.qpos).all() and np.isfinite(self.data.qvel).all())

    def raw(self) -> tuple[np.ndarray, np.ndarray]:
        """Copies of (qpos, qvel): cheap to record every step, turned into states later."""
        return self.data.qpos.copy(), self.data.qvel.copy()

    def states(self, qpos: np.ndarray, qvel: np.ndarray) -> np.ndarray:
        """State vectors [..., 4+9N] from recorded qpos/qvel [..., nq] / [..., nv]."""
        pos = qpos[..., self._qadr[:, None] + np.arange(7)]  # [..., N, 7]
        vel = qvel[..., self._vadr[:, None] + np.arange(6)]  # [..., N, 6]: lin world, ang local
        quat = pos[..., 3:7]
        pose = np.concatenate([pos[..., :2], yaw_from_quat(quat)[..., None]], axis=-1)
        body_vel = np.concatenate([rotate(quat, vel[..., 3:6]), vel[..., :3]], axis=-1)  # rot, lin
        goal = np.broadcast_to(self.goal, (*qpos.shape[:-1], self.goal.size))
        return Layout(self.n).join(qpos[..., self.pusher_qpos], pose, body_vel, goal)

    def state(self) -> np.ndarray:
        return self.states(self.data.qpos, self.data.qvel)

    def tilts(self, qpos: np.ndarray) -> np.ndarray:
        """Each box's tilt [..., N] from recorded qpos [..., nq]."""
        return tilt_from_quat(qpos[..., self._qadr[:, None] + np.arange(3, 7)])
