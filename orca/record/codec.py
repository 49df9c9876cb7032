"""The old path of the stream codecs; they live in :mod:`orca.schema.codec`, below the recorders and the replay
source, which import them from there."""

from orca.schema.codec import BY_SCHEMA, BY_TYPE, CODECS, Codec, codec_for

__all__ = ["BY_SCHEMA", "BY_TYPE", "CODECS", "Codec", "codec_for"]
