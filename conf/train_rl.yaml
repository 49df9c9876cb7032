# `orca train-rl`: PPO (brax's, on JAX) on the batched MJX twin of a sim task's Gymnasium env (the `rl` extra).
# task=<name> picks conf/task/<name>.yaml (its reward, reset randomisation, episode length); task.<key>=<value>
# overrides it.  Defaults are sized for a GPU (thousands of envs); `orca train-rl task=cube num_envs=8 ...` on CPU.
defaults:
  - task: cube
  - _self_

num_timesteps: 50_000_000
num_envs: 4096
episode_length: null      # null = the task's max_episode_steps (200 steps of 10 ms)
action_scale: 0.5         # target = nominal + action_scale * a * half range of motion (orca/learn/rl_actions.py)
unroll_length: 20
batch_size: 256
num_minibatches: 32
num_updates_per_batch: 4
learning_rate: 3.0e-4
entropy_cost: 1.0e-2
discounting: 0.97
reward_scaling: 1.0
clipping_epsilon: 0.3
max_grad_norm: 1.0
normalize_observations: true
policy_hidden: [256, 256, 128]
value_hidden: [256, 256, 256]
activation: swish
num_evals: 20             # evaluations (and checkpoints) over the run: the points of the curve
num_eval_envs: 128
seed: 0
x64: false                # float64 physics (slower; the CPU agreement test uses it)
output_dir: null          # null = outputs/train_rl/<date>/<time>_<task>
resume: false             # continue the run in output_dir from its newest checkpoint
