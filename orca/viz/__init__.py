"""Seeing the hand: the URDF as a posable scene, and its views in Foxglove (MCAP, WebSocket) and Rerun.

:mod:`orca.viz.scene` turns the shipped URDF into a link tree with primitive visuals and the per-joint transforms
for a joint vector; :mod:`orca.viz.foxglove_msgs` and :mod:`orca.viz.rerun_log` draw it with each viewer's own
types.  ``viz=foxglove`` / ``viz=rerun`` (modules :mod:`orca.viz.foxglove`, :mod:`orca.viz.rerun`) are recorders
that tap every stream of a pipeline without slowing it: they hand values to a worker thread that keeps only the
newest of each stream.
"""
