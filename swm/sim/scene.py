"""Procedural MJCF for the pushing table with N free boxes (docs/definitions.md#environment)."""

from __future__ import annotations


def _vec(values) -> str:
    return " ".join(f"{float(v):g}" for v in values)


def scene_xml(n: int, env: dict) -> str:
    """MJCF text for a table, four walls, a two-axis pusher and ``n`` boxes.

    Boxes use ``<freejoint/>``, which takes no joint defaults: the joint damping and
    armature defaults act on the pusher's slide joints only.
    """
    table, box, pusher = env["table"], env["box"], env["pusher"]
    hx, hy, hz = table["half_size"]
    wall_t, wall_h = table["wall_half_thickness"], table["wall_half_height"]
    wall_z = table["z"] + hz + wall_h
    walls = [
        ("wall_n", (0, hy, wall_z), (hx, wall_t, wall_h)),
        ("wall_s", (0, -hy, wall_z), (hx, wall_t, wall_h)),
        ("wall_e", (hx, 0, wall_z), (wall_t, hy, wall_h)),
        ("wall_w", (-hx, 0, wall_z), (wall_t, hy, wall_h)),
    ]
    wall_xml = "\n".join(
        f'    <geom name="{name}" type="box" pos="{_vec(pos)}" size="{_vec(size)}"/>' for name, pos, size in walls
    )
    half = box["half_size"]
    boxes_xml = "\n".join(
        f'    <body name="box{i}" pos="0 0 {box["z"]:g}">\n'
        f'      <freejoint name="box{i}"/>\n'
        f'      <geom type="box" size="{half:g} {half:g} {half:g}" mass="{box["mass"]:g}"'
        f' friction="{_vec(box["friction"])}"/>\n'
        f"    </body>"
        for i in range(n)
    )
    limit = pusher["range"]
    geom, joint = env["geom"], env["joint"]
    return f"""<mujoco model="tabletop_{n}">
  <option timestep="{env["timestep"]:g}" integrator="{env["integrator"]}" gravity="0 0 {env["gravity"]:g}"/>
  <default>
    <geom condim="{geom["condim"]}" friction="{_vec(geom["friction"])}" solref="{_vec(geom["solref"])}"/>
    <joint damping="{joint["damping"]:g}" armature="{joint["armature"]:g}"/>
  </default>
  <worldbody>
    <geom name="table" type="box" pos="0 0 {table["z"]:g}" size="{_vec(table["half_size"])}"/>
{wall_xml}
    <site name="goal" pos="{_vec(env["goal"])} {env["goal_z"]:g}" size="{env["success_radius"]:g}" rgba="0 1 0 0.3"/>
    <body name="pusher" pos="0 0 {pusher["z"]:g}">
      <joint name="pusher_x" type="slide" axis="1 0 0" range="{-limit:g} {limit:g}" limited="true"/>
      <joint name="pusher_y" type="slide" axis="0 1 0" range="{-limit:g} {limit:g}" limited="true"/>
      <geom type="sphere" size="{pusher["radius"]:g}" mass="{pusher["mass"]:g}" friction="{_vec(pusher["friction"])}"/>
    </body>
{boxes_xml}
  </worldbody>
  <actuator>
    <position name="act_x" joint="pusher_x" kp="{env["actuator_kp"]:g}" ctrlrange="{-limit:g} {limit:g}" ctrllimited="true"/>
    <position name="act_y" joint="pusher_y" kp="{env["actuator_kp"]:g}" ctrlrange="{-limit:g} {limit:g}" ctrllimited="true"/>
  </actuator>
</mujoco>
"""
