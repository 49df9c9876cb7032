"""The Python API a script calls, one layer above the components and the runner.

Teleop (:mod:`orca.api.teleop`: ``run``, ``run_local``, the hand sinks), the operator-side publishers
(:mod:`orca.api.publish`, :mod:`orca.api.publishers`) and the Quest helpers behind ``orca quest``
(:mod:`orca.api.quest`).  Each composes the same Hydra config ``orca run`` would and runs it, so the calls and the
CLI share one pipeline.  The names users know keep their old paths (``from orca.teleop import run``,
``from orca.teleop.sources import MediaPipePublisher``): those modules re-export from here.
"""
