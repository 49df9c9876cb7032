# `orca train`: LeRobot's own training (lerobot-train) on a LeRobot dataset recorded by orca (or any v3 dataset).
# Swap the policy with policy=<name> (conf/policy/); any lerobot policy field is policy.<field>=<value>.
defaults:
  - policy: act
  - _self_

dataset:
  root: outputs/datasets/orca-cube   # the dataset folder (`orca record` prints it)
  repo_id: null                      # null = local/<folder name>; a Hub id with root=null loads from the Hub
  episodes: null                     # train on a subset, e.g. [0,1,2]
steps: 100000            # LeRobot's default
batch_size: 8            # LeRobot's default
num_workers: 4
seed: 1000
device: auto             # cuda when there is one, else cpu
output_dir: null         # null = outputs/train/<date>/<time>_<policy>
job_name: null
save_freq: 20000
log_freq: 200
resume: false            # continue the run in output_dir from its last checkpoint
wandb: false
push_to_hub: false
policy_repo_id: null     # '<hf user>/<model>' when push_to_hub=true
gpus: 1                  # >1: lerobot's multi-GPU training on this machine (accelerate launch --multi_gpu)
accelerate_args: []      # more `accelerate launch` options, e.g. ["--mixed_precision=bf16"]
lerobot_args: []         # passed verbatim to lerobot-train, e.g. ["--optimizer.lr=1e-4"]
