"""MCAP with JSON-schema channels, made crash-safe.

mcap 1.6 writes the summary only in ``finish()``; a killed writer leaves a file that
``make_reader`` cannot index. Everything here therefore reads by a linear scan of the records
(``StreamReader``), which recovers every complete chunk of a truncated file, and
:meth:`McapLog.rebuild` copies what survived into a fresh, indexed file so a resumed run can
go on writing where the dead one stopped. Messages are JSON, never pickle: a recording from
someone else is safe to open.
"""

from __future__ import annotations

import json
import os
import struct
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Iterator

import zstandard
from mcap.exceptions import EndOfFile, InvalidMagic, McapError
from mcap.records import Attachment, Channel, Footer, Header, Message, Metadata, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer

from f3l_cli import __version__
from f3l_cli.errors import RecordingError

DEFAULT_CHUNK_SIZE = 256 * 1024
_COMPRESSION = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}
# What a torn tail raises inside mcap's record parsers.
_TRUNCATION_ERRORS = (EndOfFile, struct.error, McapError, zstandard.ZstdError, ValueError, EOFError)


def foxglove_time(time_ns: int) -> dict[str, int]:
    """Foxglove's time object for a nanosecond timestamp."""
    return {"sec": int(time_ns) // 1_000_000_000, "nsec": int(time_ns) % 1_000_000_000}


class McapLog:
    """An MCAP writer with JSON channels by topic name; also a context manager.

    Call :meth:`flush` after each unit of work that must survive a kill (a rollout): it closes
    the chunk in progress, so a linear scan recovers it.
    """

    def __init__(self, path: str | os.PathLike, *, profile: str = "f3l", compression: str = "zstd",
                 chunk_size: int = DEFAULT_CHUNK_SIZE):
        if compression not in _COMPRESSION:
            raise RecordingError(f"compression must be one of {sorted(_COMPRESSION)}, got {compression!r}")
        self.path = Path(path)
        try:
            self._file = open(self.path, "wb")
            self._writer = Writer(self._file, chunk_size=chunk_size, compression=_COMPRESSION[compression])
            self._writer.start(profile=profile, library=f"f3l {__version__}")
        except OSError as exc:
            raise RecordingError(f"cannot write {self.path}: {exc.strerror or exc}") from exc
        self._schemas: dict[tuple[str, str], int] = {}
        self._channels: dict[str, tuple[int, str]] = {}  # topic -> (channel id, schema text)
        self._sequence: dict[str, int] = {}
        self._closed = False

    # -- writing ---------------------------------------------------------------------------
    def channel(self, topic: str, schema_name: str, schema_dict: dict) -> int:
        """Register (once) a JSON channel on ``topic`` whose messages follow ``schema_dict``."""
        schema_text = json.dumps(schema_dict, sort_keys=True)
        if topic in self._channels:
            channel_id, known = self._channels[topic]
            if known != schema_text:
                raise RecordingError(f"topic {topic!r} is already registered with another schema")
            return channel_id
        key = (schema_name, schema_text)
        with self._guard():
            if key not in self._schemas:
                self._schemas[key] = self._writer.register_schema(schema_name, "jsonschema", schema_text.encode())
            channel_id = self._writer.register_channel(topic, "json", self._schemas[key])
        self._channels[topic] = (channel_id, schema_text)
        self._sequence[topic] = 0
        return channel_id

    def write(self, topic: str, log_time_ns: int, message_dict: dict) -> None:
        """Append one JSON message to a registered topic."""
        if topic not in self._channels:
            raise RecordingError(f"topic {topic!r} has no channel; call channel() first")
        try:
            data = json.dumps(message_dict, separators=(",", ":"), allow_nan=False).encode()
        except (TypeError, ValueError) as exc:
            raise RecordingError(f"message on {topic!r} is not finite JSON: {exc}") from exc
        self._add_message(self._channels[topic][0], topic, int(log_time_ns), data)

    def _add_message(self, channel_id: int, topic: str, log_time_ns: int, data: bytes,
                     publish_time_ns: int | None = None) -> None:
        self._sequence[topic] += 1
        with self._guard():
            self._writer.add_message(channel_id, log_time_ns, data,
                                     log_time_ns if publish_time_ns is None else publish_time_ns,
                                     self._sequence[topic])

    def metadata(self, name: str, data: dict[str, str]) -> None:
        """A named string-to-string record (provenance, settings)."""
        with self._guard():
            self._writer.add_metadata(name, {str(k): str(v) for k, v in data.items()})

    def attachment(self, name: str, media_type: str, data: bytes, log_time_ns: int = 0) -> None:
        """A named blob (a checkpoint, a URDF)."""
        with self._guard():
            self._writer.add_attachment(create_time=log_time_ns, log_time=log_time_ns, name=name,
                                        media_type=media_type, data=bytes(data))

    def flush(self, fsync: bool = False) -> None:
        """Close the chunk in progress and hand it to the OS (and the disk with ``fsync``)."""
        with self._guard():
            self._writer.flush()
            if fsync:
                os.fsync(self._file.fileno())

    def close(self) -> None:
        """Write the summary and close; safe to call twice."""
        if self._closed:
            return
        self._closed = True
        with self._guard():
            self._writer.finish()
            self._file.close()

    def __enter__(self) -> "McapLog":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _guard(self):
        return _OsErrors(self.path)

    # -- resuming --------------------------------------------------------------------------
    @classmethod
    def rebuild(cls, path: str | os.PathLike, keep: Callable[[str, int, dict], bool] | None = None,
                schemas: dict[str, tuple[str, dict]] | None = None, into: str | os.PathLike | None = None,
                **options) -> "McapLog":
        """Reopen a (possibly truncated) recording for writing.

        Every complete record is copied into a new file that replaces ``path`` (or is written
        as ``into``) atomically; messages for which ``keep(topic, log_time_ns, message)`` is
        false are dropped (a resumed run drops the rollouts it will redo). ``schemas`` (topic ->
        (name, schema)) registers today's channels first, so messages an older version wrote
        continue on them. Returns the open log, ready to append.
        """
        path = Path(path)
        target = Path(into) if into is not None else path
        tmp = target.with_name(target.name + ".rebuild")
        scan = _scan(path) if path.exists() else iter(())
        log = cls(tmp, **options)
        for topic, (name, schema) in (schemas or {}).items():
            log.channel(topic, name, schema)
        channels: dict[int, Channel] = {}
        found: dict[int, Schema] = {}
        for record in scan:
            if isinstance(record, Schema):
                found[record.id] = record
            elif isinstance(record, Channel):
                channels[record.id] = record
            elif isinstance(record, Message) and record.channel_id in channels:
                channel = channels[record.channel_id]
                message = json.loads(record.data)
                if keep is not None and not keep(channel.topic, record.log_time, message):
                    continue
                if channel.topic not in log._channels:
                    stored = found.get(channel.schema_id)
                    log.channel(channel.topic, stored.name if stored else "",
                                json.loads(stored.data) if stored else {})
                log._add_message(log._channels[channel.topic][0], channel.topic, record.log_time,
                                 record.data, record.publish_time)
            elif isinstance(record, Metadata):
                log.metadata(record.name, record.metadata)
            elif isinstance(record, Attachment):
                log.attachment(record.name, record.media_type, record.data, record.log_time)
        log.flush(fsync=True)
        os.replace(tmp, target)
        log.path = target
        return log


class _OsErrors:
    """Turn a full disk or a vanished directory into a RecordingError naming the file."""

    def __init__(self, path: Path):
        self.path = path

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        if isinstance(exc, OSError):
            raise RecordingError(f"cannot write {self.path}: {exc.strerror or exc}") from exc
        return False


# -- reading -------------------------------------------------------------------------------
@dataclass
class ScanReport:
    """What a linear scan found: counts and whether the file ended early."""

    messages: int = 0
    attachments: int = 0
    metadata: int = 0
    complete: bool = False
    profile: str = ""
    topics: dict[str, int] = field(default_factory=dict)


def _scan(path: str | os.PathLike, report: ScanReport | None = None) -> Iterator:
    """Every complete record of the file in order; a torn tail ends the scan quietly."""
    try:
        handle = open(path, "rb")
    except OSError as exc:
        raise RecordingError(f"cannot read {path}: {exc.strerror or exc}") from exc
    with handle:
        records = StreamReader(handle, record_size_limit=1 << 30).records
        while True:
            try:
                record = next(records)
            except StopIteration:
                if report is not None:
                    report.complete = True
                return
            except InvalidMagic as exc:
                if handle.tell() <= 8:
                    raise RecordingError(f"{path} is not an MCAP file") from exc
                if report is not None:  # the closing magic is torn
                    report.complete = False
                return
            except _TRUNCATION_ERRORS:
                return
            if isinstance(record, Header) and report is not None:
                report.profile = record.profile
            if isinstance(record, Footer) and report is not None:
                report.complete = True
            yield record


def read_messages(path: str | os.PathLike, topics: Iterable[str] | None = None
                  ) -> Iterator[tuple[str, int, dict]]:
    """``(topic, log_time_ns, message)`` in file order, salvaging a truncated file."""
    wanted = None if topics is None else set([topics] if isinstance(topics, str) else topics)
    channels: dict[int, str] = {}
    for record in _scan(path):
        if isinstance(record, Channel):
            channels[record.id] = record.topic
        elif isinstance(record, Message):
            topic = channels.get(record.channel_id)
            if topic is not None and (wanted is None or topic in wanted):
                try:
                    message = json.loads(record.data)
                except ValueError as exc:
                    raise RecordingError(f"{path}: message on {topic!r} is not JSON") from exc
                yield topic, record.log_time, message


def read_attachments(path: str | os.PathLike) -> Iterator[tuple[str, str, bytes]]:
    """``(name, media_type, data)`` of every complete attachment."""
    for record in _scan(path):
        if isinstance(record, Attachment):
            yield record.name, record.media_type, record.data


def read_metadata(path: str | os.PathLike) -> dict[str, dict[str, str]]:
    """Metadata records by name (a later record of the same name wins)."""
    return {r.name: dict(r.metadata) for r in _scan(path) if isinstance(r, Metadata)}


def scan_report(path: str | os.PathLike) -> ScanReport:
    """Counts per topic and whether the writer finished the file."""
    report = ScanReport()
    channels: dict[int, str] = {}
    for record in _scan(path, report):
        if isinstance(record, Channel):
            channels[record.id] = record.topic
        elif isinstance(record, Message):
            report.messages += 1
            topic = channels.get(record.channel_id, "?")
            report.topics[topic] = report.topics.get(topic, 0) + 1
        elif isinstance(record, Attachment):
            report.attachments += 1
        elif isinstance(record, Metadata):
            report.metadata += 1
    return report


def salvage(path: str | os.PathLike, into: str | os.PathLike | None = None) -> ScanReport:
    """Rewrite a truncated recording as a complete, indexed file, in place or as ``into``;
    returns the new file's counts."""
    McapLog.rebuild(path, into=into).close()
    return scan_report(into if into is not None else path)
