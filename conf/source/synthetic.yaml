# A procedural human hand (no camera needed): open/close, single fingers, thumb pinches, wrist motion.
type: synthetic
rate_hz: 30
handedness: right
seed: ${seed}
segment_s: 0.8
hold_fraction: 0.35
noise_m: 0.0005
wrist_motion: true
wrist_amplitude_m: 0.05     # wrist translation swing (m)
wrist_amplitude_rad: 0.35   # wrist rotation swing (rad)
forearm: true              # report the elbow->wrist direction, so the retargeter sets the wrist joint
wrist_flex_amplitude_rad: 0.4
scale: 1.0
cycles: null
