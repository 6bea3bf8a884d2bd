"""Read an episode log back, including the partial ones a crash or a kill leaves behind.

A finished file is read with the indexed (summary-based) reader. A file that was cut short
(SIGKILL, full disk, a copy in progress) has no footer, which makes the indexed reader fail; then
the records are streamed from the start up to the break, and what was lost is described in
:attr:`EpisodeLog.skipped` instead of surfacing a deep traceback. Only a file from which nothing
can be read at all raises :class:`LogReadError`.
"""

from __future__ import annotations

import json
import logging
import os
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any, NamedTuple

from mcap.reader import SeekingReader
from mcap.records import Channel, Footer, Message, Schema
from mcap.stream_reader import StreamReader

from defix_sumo.errors import UserError

logger = logging.getLogger(__name__)

MCAP_MAGIC = b"\x89MCAP0\r\n"
_MAX_DECODE_NOTES = 20


class LogReadError(UserError):
    """Nothing could be read from ``path`` (missing, not MCAP, or broken before any record)."""

    def __init__(self, path: Path | str, reason: str) -> None:
        self.path = Path(path)
        self.reason = reason
        super().__init__(f"cannot read episode log {self.path}: {reason}")


class LogMessage(NamedTuple):
    """One decoded message."""

    topic: str
    time_s: float
    """MCAP log time (SUMO time) [s]."""
    data: dict[str, Any]


@dataclass
class EpisodeLog:
    """The decoded content of one episode file.

    Attributes:
        path: The file read.
        channels: Topic → ``[(time_s, message), ...]`` in file order.
        route_info: The ``/route_info`` message, if present.
        infractions: The ``/infractions`` messages.
        result: The ``/result`` message, if present (absent when the run was killed).
        skipped: What could not be read, human-readable; empty for an intact file.
        complete: Whether the file was finished (read through its index).
        declared: Every topic the file declares a channel for, with or without messages
            (the recorder declares all of its topics up front, so an empty ``/infractions``
            means "none happened", a missing one "not recorded").
    """

    path: Path
    channels: dict[str, list[tuple[float, dict[str, Any]]]] = field(default_factory=dict)
    route_info: dict[str, Any] | None = None
    infractions: list[dict[str, Any]] = field(default_factory=list)
    result: dict[str, Any] | None = None
    skipped: list[str] = field(default_factory=list)
    complete: bool = False
    declared: set[str] = field(default_factory=set)

    def topic(self, name: str) -> list[tuple[float, dict[str, Any]]]:
        """Messages of ``name`` (empty list when the topic is absent)."""
        return self.channels.get(name, [])

    @property
    def message_count(self) -> int:
        """Number of decoded messages over all topics."""
        return sum(len(v) for v in self.channels.values())


def _check_magic(path: Path) -> None:
    try:
        with path.open("rb") as f:
            head = f.read(len(MCAP_MAGIC))
    except OSError as exc:
        raise LogReadError(path, f"cannot open: {exc}") from None
    if len(head) < len(MCAP_MAGIC):
        raise LogReadError(path, f"not an MCAP file (only {len(head)} bytes)")
    if head != MCAP_MAGIC:
        raise LogReadError(path, f"not an MCAP file (starts with {head!r})")


class _Decoder:
    """Turns raw messages into dicts, noting (not raising on) the ones that do not decode."""

    def __init__(self, skipped: list[str]) -> None:
        self.skipped = skipped
        self.bad = 0

    def __call__(self, topic: str, encoding: str, msg: Message) -> LogMessage | None:
        try:
            if encoding != "json":
                raise ValueError(f"unsupported message encoding {encoding!r}")
            data = json.loads(msg.data)
        except (ValueError, UnicodeDecodeError) as exc:
            self.bad += 1
            if self.bad <= _MAX_DECODE_NOTES:
                self.skipped.append(f"undecodable message on {topic} at {msg.log_time} ns: {exc}")
            elif self.bad == _MAX_DECODE_NOTES + 1:
                self.skipped.append("further undecodable messages not listed")
            return None
        return LogMessage(topic, msg.log_time / 1e9, data)


def _iter_indexed(
    f: IO[bytes], topics: list[str] | None, decode: _Decoder, declared: set[str] | None = None
) -> Iterator[LogMessage]:
    """Messages via the summary index; raises if the file has no valid footer/summary."""
    reader = SeekingReader(f)
    summary = reader.get_summary()  # raises on a missing/corrupt footer (truncated file)
    if summary is None or not summary.chunk_indexes:
        # SeekingReader would silently stream instead; we want an explicit fallback.
        raise ValueError("file has no summary index")
    if declared is not None:
        declared.update(ch.topic for ch in summary.channels.values())
    for _schema, channel, msg in reader.iter_messages(topics=topics, log_time_order=False):
        decoded = decode(channel.topic, channel.message_encoding, msg)
        if decoded is not None:
            yield decoded


def _iter_stream(
    f: IO[bytes],
    topics: list[str] | None,
    decode: _Decoder,
    skipped: list[str],
    declared: set[str] | None = None,
) -> Iterator[LogMessage]:
    """Messages in file order up to the first break; the break is described in ``skipped``."""
    f.seek(0)
    channels: dict[int, Channel] = {}
    n_msgs = 0
    saw_footer = False
    unknown_channel = 0
    try:
        for record in StreamReader(f, skip_magic=False).records:
            if isinstance(record, Message):
                ch = channels.get(record.channel_id)
                if ch is None:
                    unknown_channel += 1
                    continue
                n_msgs += 1
                if topics is not None and ch.topic not in topics:
                    continue
                decoded = decode(ch.topic, ch.message_encoding, record)
                if decoded is not None:
                    yield decoded
            elif isinstance(record, Channel):
                channels[record.id] = record
                if declared is not None:
                    declared.add(record.topic)
            elif isinstance(record, Footer):
                saw_footer = True
            elif isinstance(record, Schema):
                pass
    except Exception as exc:  # noqa: BLE001 - any parse error marks the break in the file
        where = _tell(f)
        skipped.append(
            f"file truncated or corrupt after {n_msgs} messages at byte {where}: "
            f"{type(exc).__name__}: {exc}".rstrip(": ")
        )
        return
    if unknown_channel:
        skipped.append(f"{unknown_channel} messages on unknown channels")
    if not saw_footer:
        skipped.append(f"file ends after {n_msgs} messages without a footer")


def _tell(f: IO[bytes]) -> int | str:
    try:
        return f.tell()
    except (OSError, ValueError):
        return "?"


def read_log(path: Path | str, topics: Iterable[str] | None = None) -> EpisodeLog:
    """Read a whole episode file, partially if it is damaged.

    Args:
        path: An MCAP file written by :class:`~defix_sumo.record.writer.EpisodeRecorder`.
        topics: Decode only these topics (``None`` = all); mining needs two of the ten, and
            decoding the per-step ones is most of the time a full read takes.

    Returns:
        The decoded log; ``skipped`` says what was lost when the file was cut short.

    Raises:
        LogReadError: The file is missing or is not an MCAP file.
    """
    path = Path(path)
    _check_magic(path)
    wanted = None if topics is None else list(topics)
    log = EpisodeLog(path=path)
    messages: list[LogMessage] = []
    with path.open("rb") as f:
        notes: list[str] = []
        try:
            messages = list(_iter_indexed(f, wanted, _Decoder(notes), log.declared))
            log.complete = True
            log.skipped.extend(notes)
        except Exception as exc:  # noqa: BLE001 - fall back to streaming on any index failure
            logger.info("indexed read of %s failed (%s); streaming it", path, exc)
            log.skipped.append(
                f"indexed read failed, file not finished or damaged ({type(exc).__name__}: "
                f"{exc}); read sequentially up to the break"
            )
            log.declared.clear()
            messages = list(
                _iter_stream(f, wanted, _Decoder(log.skipped), log.skipped, log.declared)
            )
    for m in messages:
        log.channels.setdefault(m.topic, []).append((m.time_s, m.data))
        if m.topic == "/route_info":
            log.route_info = m.data
        elif m.topic == "/infractions":
            log.infractions.append(m.data)
        elif m.topic == "/result":
            log.result = m.data
    if log.skipped:
        logger.warning("read %s partially: %s", path, "; ".join(log.skipped))
    return log


def iter_messages(path: Path | str, topics: Iterable[str] | None = None) -> Iterator[LogMessage]:
    """Yield the messages of ``path`` (optionally only ``topics``) lazily.

    Uses the index when the file is finished and streams it otherwise; a break in a damaged file
    ends the iteration with a logged warning rather than an exception.

    Raises:
        LogReadError: The file is missing or is not an MCAP file.
    """
    path = Path(path)
    _check_magic(path)
    wanted = None if topics is None else list(topics)
    skipped: list[str] = []
    with path.open("rb") as f:
        indexed_ok = True
        try:
            reader = SeekingReader(f)
            summary = reader.get_summary()
            indexed_ok = summary is not None and bool(summary.chunk_indexes)
        except Exception:  # noqa: BLE001 - damaged footer: stream instead
            indexed_ok = False
        yielded = 0
        if indexed_ok:
            try:
                for m in _iter_indexed(f, wanted, _Decoder(skipped)):
                    yielded += 1
                    yield m
            except Exception as exc:  # noqa: BLE001 - a corrupt chunk behind a valid index
                logger.warning("%s: stopped after %d messages: %s", path, yielded, exc)
        else:
            yield from _iter_stream(f, wanted, _Decoder(skipped), skipped)
    if skipped:
        logger.warning("read %s partially: %s", path, "; ".join(skipped))


def read_attachments(path: Path | str) -> dict[str, bytes]:
    """The attachments of an episode file by name (``network/NAME.net.xml.gz``, ``route/...``).

    Read through the summary index when the file was finished, else by streaming up to the
    first break; an unreadable file has none.
    """
    from mcap.records import Attachment

    found: dict[str, bytes] = {}
    try:
        with Path(path).open("rb") as f:
            try:
                for attachment in SeekingReader(f).iter_attachments():
                    found[attachment.name] = bytes(attachment.data)
                return found
            except Exception:  # noqa: BLE001 - no index: stream what is there
                f.seek(0)
                for record in StreamReader(f, skip_magic=False).records:
                    if isinstance(record, Attachment):
                        found[record.name] = bytes(record.data)
    except Exception:  # noqa: BLE001 - a damaged tail keeps what came before it
        pass
    return found


def recorded_path(value: Any, log_path: Path | str) -> str:
    """A file path ``/route_info`` recorded, as a path to open (``""``: none recorded).

    Logs record their network and route file relative to the log's own folder, so a run folder
    moved as a whole still finds them; older logs recorded absolute paths, kept as they are.
    """
    if not value:
        return ""
    path = Path(str(value))
    if path.is_absolute():
        return str(path)
    return os.path.normpath(Path(log_path).parent / path)
