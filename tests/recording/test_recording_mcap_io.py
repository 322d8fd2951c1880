"""The MCAP layer: round trips, salvage of torn files, rebuild for resume, bad input."""

import signal
import subprocess
import sys
import time

import pytest
from mcap.reader import make_reader

from f3l_cli.errors import RecordingError
from f3l_cli.recording.mcap_io import McapLog, foxglove_time, read_attachments, read_messages, read_metadata, salvage, scan_report

SCHEMA = {"type": "object", "properties": {"i": {"type": "integer"}}}


def _write(path, n, flush_each=True):
    with McapLog(path) as log:
        log.channel("/rollout", "f3l.Rollout", SCHEMA)
        log.metadata("run", {"seed": 3})
        for i in range(n):
            log.write("/rollout", 1000 + i, {"i": i})
            if flush_each:
                log.flush()
        log.attachment("note.txt", "text/plain", b"hello")


def test_round_trip_is_indexed_and_complete(tmp_path):
    path = tmp_path / "a.mcap"
    _write(path, 50)
    assert [m["i"] for _, _, m in read_messages(path)] == list(range(50))
    assert read_metadata(path) == {"run": {"seed": "3"}}
    assert list(read_attachments(path)) == [("note.txt", "text/plain", b"hello")]
    with open(path, "rb") as f:
        assert make_reader(f).get_summary().statistics.message_count == 50
    assert scan_report(path).complete


def test_every_truncation_keeps_a_prefix_of_flushed_messages(tmp_path):
    path = tmp_path / "a.mcap"
    _write(path, 30)
    data = path.read_bytes()
    cut_path = tmp_path / "cut.mcap"
    previous = 0
    for cut in range(0, len(data), 37):
        cut_path.write_bytes(data[:cut])
        got = [m["i"] for _, _, m in read_messages(cut_path)]
        assert got == list(range(len(got)))  # a prefix, nothing invented
        assert len(got) >= previous
        previous = len(got)
    assert previous >= 29


def test_salvage_makes_a_readable_indexed_file(tmp_path):
    path = tmp_path / "a.mcap"
    _write(path, 40)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) * 2 // 3])
    before = [m for _, _, m in read_messages(path)]
    report = salvage(path)
    assert report.complete and report.messages == len(before) > 0
    with open(path, "rb") as f:
        assert make_reader(f).get_summary() is not None


def test_rebuild_drops_what_keep_rejects_and_appends(tmp_path):
    path = tmp_path / "a.mcap"
    _write(path, 10)
    log = McapLog.rebuild(path, keep=lambda topic, t, m: m["i"] < 4)
    assert log.channel("/rollout", "f3l.Rollout", SCHEMA)  # idempotent, same schema
    log.write("/rollout", 5000, {"i": 99})
    log.close()
    assert [m["i"] for _, _, m in read_messages(path)] == [0, 1, 2, 3, 99]
    assert read_metadata(path)["run"] == {"seed": "3"}


def test_writer_killed_with_sigkill_loses_nothing_flushed(tmp_path):
    path = tmp_path / "k.mcap"
    code = (
        "import sys,time\n"
        "from f3l_cli.recording.mcap_io import McapLog\n"
        f"log=McapLog({str(path)!r})\n"
        "log.channel('/r','s',{})\n"
        "i=0\n"
        "while True:\n"
        "    log.write('/r', i, {'i': i}); log.flush(); i+=1\n"
        "    if i == 200: print('ready', flush=True)\n"
    )
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE)
    assert proc.stdout.readline().strip() == b"ready"
    time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    got = [m["i"] for _, _, m in read_messages(path)]
    assert len(got) >= 200 and got == list(range(len(got)))
    assert not scan_report(path).complete


def test_foreign_and_missing_files_are_refused(tmp_path):
    foreign = tmp_path / "x.mcap"
    foreign.write_bytes(b"PK\x03\x04 this is a zip file, not a recording")
    with pytest.raises(RecordingError, match="not an MCAP file"):
        list(read_messages(foreign))
    with pytest.raises(RecordingError, match="cannot read"):
        list(read_messages(tmp_path / "missing.mcap"))


def test_bad_messages_are_refused_by_name(tmp_path):
    with McapLog(tmp_path / "b.mcap") as log:
        with pytest.raises(RecordingError, match="no channel"):
            log.write("/nope", 0, {})
        log.channel("/r", "s", SCHEMA)
        with pytest.raises(RecordingError, match="not finite JSON"):
            log.write("/r", 0, {"cost": float("nan")})
        with pytest.raises(RecordingError, match="another schema"):
            log.channel("/r", "s", {"type": "array"})


def test_foxglove_time_splits_nanoseconds():
    assert foxglove_time(3_000_000_007) == {"sec": 3, "nsec": 7}
