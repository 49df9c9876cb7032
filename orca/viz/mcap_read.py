"""Reading a Foxglove MCAP back without Foxglove: protobuf messages decoded with the schema stored in the file.

For tests and figures (what the 3D panel would draw, checked or rendered offline); JSON channels are parsed.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any


def protobuf_class(name: str, data: bytes) -> Any:
    """The message class of ``name`` from a FileDescriptorSet (an MCAP protobuf schema's data)."""
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    fds = descriptor_pb2.FileDescriptorSet.FromString(data)
    pool = descriptor_pool.DescriptorPool()
    pending = list(fds.file)
    stuck = 0
    while pending:  # add files after their dependencies
        fd = pending.pop(0)
        try:
            pool.Add(fd)
            stuck = 0
        except TypeError:
            pending.append(fd)
            stuck += 1
            if stuck > len(pending):
                raise
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(name))


def iter_decoded(path: str | Path) -> Iterator[tuple[str, str, int, Any]]:
    """``(topic, schema name, log_time ns, decoded message)`` for every message, in log-time order."""
    from mcap.reader import make_reader

    classes: dict[int, Any] = {}
    with open(path, "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages(log_time_order=True):
            if channel.message_encoding == "protobuf" and schema is not None:  # MCAP requires a schema for it
                cls = classes.get(schema.id)
                if cls is None:
                    cls = classes[schema.id] = protobuf_class(schema.name, bytes(schema.data))
                value = cls.FromString(message.data)
            elif channel.message_encoding == "json":
                value = json.loads(message.data)
            else:
                continue
            yield channel.topic, schema.name if schema else "", message.log_time, value
