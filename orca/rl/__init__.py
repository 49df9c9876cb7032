"""Reinforcement learning on the batched (MJX) sim envs: brax PPO training (``orca train-rl``, the ``rl`` extra).

The trained policy is exported to NumPy and evaluated on the CPU Gymnasium env by ``orca eval``
(:mod:`orca.learn.rl_policy`, which needs no JAX).
"""
