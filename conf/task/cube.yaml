# In-hand cube reorientation (OrcaHandRightCubeOrientation-v1): palm-up right hand, a 36 mm 80 g cube whose red
# face starts down; turn it up.  Observation 51 = qpos 24 + qvel 23 + red-face world normal 3 + alignment 1.
# The scene's collision set stays `legacy` (the primitives models/plans/cube_right.npz was optimised on).
name: cube
text: rotate the cube so the red face points up
env_id: OrcaHandRightCubeOrientation-v1
entry_point: orca.sim.envs.cube:OrcaHandRightCubeOrientation
side: right
scene: cube_right
fps: 100                # control rate: timestep 2 ms x frame_skip 5
frame_skip: 5
render_fps: 30
cameras: [top, wrist]
camera_width: 224
camera_height: 224
max_episode_steps: 200
success_angle_deg: 15   # success: the red face points within this angle of world up
drop_height_m: 0.12     # dropped: the cube centre falls below this height (the palm centre is at 0.16 m)
reward:
  alignment: 0.5        # x (alignment + 1), alignment = cos(angle between red normal and up)
  height: 0.1           # x clip(z - drop_height, 0, height_span) / height_span
  height_span_m: 0.06
  drop: 1.0             # subtracted on a drop
reset:                  # default randomisation of every reset (override per reset through `options`)
  cube_xy_jitter_m: 0.004
  cube_yaw: random      # random | fixed
  initial_red_face: down  # down | random
  hand_noise_rad: 0.02
  settle_steps: 25      # physics steps (2 ms) with the hand holding still before the first observation
randomize:              # domain randomisation at every reset, seeded by reset(seed=...); off by default (docs/sim.md)
  enabled: false
  friction: [0.7, 1.3]          # x sliding friction of every geom
  object_mass: [0.8, 1.2]       # x cube mass
  object_size: [0.95, 1.05]     # x cube edge
  actuator_gain: [0.8, 1.2]     # x servo kp
  actuator_force: [0.8, 1.2]    # x servo force limit
  joint_damping: [0.7, 1.3]     # x joint damping
  action_latency_steps: [0, 2]  # control periods (10 ms) an action waits, inclusive
  camera_pos_m: 0.005           # ± per axis, every camera
  camera_rot_rad: 0.02          # ± about a random axis, every camera
  light: [0.7, 1.3]             # x brightness of the lights and the headlight
