"""`f3l inspect FILE`: what a recording file holds, read by a linear scan, as data and as text.

A file cut short (a walk or a run killed mid-way) is read up to its last complete chunk and says
so; a walk's recording (`sim.telemetry`) adds its settings, how much of it was recorded and its
result.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from f3l_cli.errors import RecordingError
from f3l_cli.recording.mcap_io import read_messages, read_metadata, scan_report
from f3l_cli.sim.cost import CONTROL_DT


def describe_recording(path: str | Path) -> dict:
    """Messages per topic, attachments and metadata and, for a walk, its settings, how much of it
    was recorded and its result."""
    report = scan_report(path)
    if not report.complete and not (report.messages or report.attachments or report.metadata):
        raise RecordingError(f"{path} holds no records: it is empty, or was cut before its first one")
    meta = read_metadata(path)
    out: dict[str, Any] = {"recording_of": "walk" if "f3l.walk" in meta else "run" if "run" in meta else "unknown",
                           "path": str(path), "complete": report.complete, "messages": report.topics,
                           "attachments": report.attachments, "metadata": meta}
    if out["recording_of"] == "walk":
        settings = meta["f3l.walk"]
        states = [(t, m) for _, t, m in read_messages(path, "/walk_state")]
        result = [m for _, _, m in read_messages(path, "/walk_result")]
        out["walk"] = {"settings": settings, "steps": len(states),
                       "recorded_s": round((len(states) - 1) * CONTROL_DT, 3) if states else 0.0,
                       "duration_s": float(settings.get("duration_s", "nan")),
                       "final_torso_height": states[-1][1]["torso_height"] if states else None,
                       "result": result[-1] if result else None}
    return out


def render_recording(info: dict) -> str:
    """`describe_recording`'s report as the lines `f3l inspect FILE` prints."""
    counts = ", ".join(f"{k} {v}" for k, v in sorted(info["messages"].items()))
    state = "complete" if info["complete"] else "TRUNCATED (read up to its last complete chunk)"
    lines = [f"{info['recording_of']} recording {info['path']}: {state}", f"  {counts}; {info['attachments']} attachments"]
    walk = info.get("walk")
    if walk:
        s = walk["settings"]
        lines.insert(1, f"  slopes s_frontal {s.get('s_frontal')}, s_lateral {s.get('s_lateral')} rad; engine "
                        f"{s.get('engine')}; started {s.get('wall_start', '?')}")
        r = walk["result"]
        if r is not None:
            fall = f"fell at {r['fall_time']:.2f} s" if r["fell"] else "no fall"
            lines.append(f"  {walk['recorded_s']:g} s recorded; {fall}; {r['distance_forward']:.2f} m forward; "
                         f"cost {r['cost']:.4g} (the thesis'), normalized cost {r['normalized_cost']:.4g}")
        else:
            lines.append(f"  {walk['recorded_s']:g} s of the {walk['duration_s']:g} s walk recorded; no result "
                         "(the walk was stopped before it ended)")
        if not info["complete"]:
            lines.append("  `f3l inspect FILE --salvage OUT.mcap` writes an indexed copy for Foxglove")
    return "\n".join(lines)
