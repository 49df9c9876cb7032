"""Shared schemas: what a recorded frame, a policy input and a stream message look like.

:mod:`orca.schema.contract` (the one observation contract: LeRobot keys, units, camera sizes, task text) and
:mod:`orca.schema.codec` (JSON codecs and JSON Schemas of the stream types) are used by the recorders, the sources
and learning alike, so they sit one layer below all three and import only ``orca.core``.
"""
