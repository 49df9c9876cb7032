# Key-vector retargeting: human landmarks -> Orcahand joints (docs/retarget.md).  Lengths m, angles rad.
# Defaults chosen by measurement on the 621 real frames (benchmarks/results_retarget.md).
type: keyvector
urdf: null                  # null = the shipped URDF of hand.side
calibration_frames: 15      # good frames whose median bone lengths set the scale; 0 = the robot's own lengths
refine_window: 300          # then refined every 30 good frames from the median of the last 300 (0 = never)
# objective: Huber on key vectors (PIP/tip, thumb MCP/IP/tip), distal directions, thumb->fingertip pinches
scaling: global             # global: one robot/human hand-length ratio; segment: per-bone lengths at the knuckles
huber_delta: 0.01           # m: quadratic below, linear above
tip_weight: 1.0
intermediate_weight: 0.5    # PIPs, thumb IP
thumb_mcp_weight: 0.3
direction_weight: 0.1
direction_lever: 0.05
pinch_far_weight: 0.2
pinch_near_weight: 30.0
pinch_d1: 0.02              # human thumb-tip distance below which a pinch is full ...
pinch_d2: 0.05              # ... and above which there is none
smoothness: 3.0e-4          # weight of 1/2 |q - q_prev|^2
regularisation: 1.0e-7      # weight of 1/2 |q - neutral|^2
# solver: lm (ours, projected Levenberg-Marquardt), lbfgsb or slsqp (scipy)
solver: lm
max_iterations: 5
tolerance: 1.0e-3           # rad
ftol: 1.0e-2
one_euro: {enabled: true, min_cutoff: 1.0, beta: 600.0, d_cutoff: 1.0}
output_alpha: 1.0           # output low-pass y += alpha (x - y); 1 = off
wrist: forearm              # from the forearm direction when the source gives one, else neutral
assumed_fps: 30.0           # frames without a time (offline arrays) are taken as 1/assumed_fps apart
