# A demonstrator that plays one joint-target plan from every episode's reset (task=cube: the plan optimised offline
# by experiments/cube_plan.py to succeed from the task's reset distribution; models/plans/cube_right.npz).  Every
# demonstration is the same smooth motion, like a practised operator's: what behaviour cloning learns best from.
type: plan
plan: null            # plan file (.npz); null = the task's shipped plan (models/plans/<task>_<side>.npz)
time_scale: 1.0       # play the plan this many times faster
