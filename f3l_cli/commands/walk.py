"""`f3l walk`: one DARwIn-OP episode in PyBullet or MuJoCo, with its JSON summary, plot and MCAP telemetry.

The summary JSON goes to stdout (and to --json); progress and notes go to stderr. Every output
path is checked before the episode starts (a walk takes minutes: a typo must not cost them).
The summary carries the thesis' cost, which is defined on its 100 s episode and grows as an
episode shortens, beside the normalized one, which compares across episode lengths.
"""

from __future__ import annotations

import json
import math
import os
import signal
import sys
from pathlib import Path
from typing import Optional

import typer

from f3l_cli.errors import InputError, Interrupted
from f3l_cli.sim.episode_config import described, named_as

COST_NOTE = ("cost: the thesis' C_final (section 5.3.3), defined on its 100 s episode: the shorter the episode, "
             "the higher the cost of the same walk; normalized_cost: the same with the rewards scaled to 100 s, "
             "comparable across episode lengths (equal to cost on a 100 s episode)")


#: the flag that sets each episode setting (EpisodeConfig) as given: `_option` builds it from the
#: setting's default and help (all but --param, NAME=VALUE items), and a refused setting is
#: reported under it
FLAGS = {"s_frontal": "--s-frontal", "s_lateral": "--s-lateral", "duration_s": "--duration", "fade_s": "--fade",
         "hold_s": "--hold", "engine": "--engine", "physics_hz": "--physics-hz",
         "solver_iterations": "--solver-iterations", "noise.servo_rad": "--servo-noise",
         "noise.imu_rad": "--imu-noise", "noise.seed": "--noise-seed", "gui": "--gui", "params": "--param"}


def _option(setting: str, more: str = ""):
    """The Typer option of an episode setting: its flag, and the setting's default and description
    (with `more` said after it)."""
    default, help_text = described(setting)
    return typer.Option(default, FLAGS[setting], help=f"{help_text} {more}".rstrip())


def _parse_params(items: list[str]) -> dict[str, float]:
    """NAME=VALUE items as numbers by name (the names and values are the episode's to check)."""
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep:
            raise InputError(f"--param {item!r}: expected NAME=VALUE")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise InputError(f"--param {item!r}: {value!r} is not a number") from None
    return out


def _parse_heading(text: str):
    """'30' (degrees) or a schedule 'T:DEG,T:DEG,...' (start time s : goal deg)."""
    from f3l_cli.sim.episode import constant_heading, heading_schedule

    try:
        pairs = [("0", text)] if ":" not in text else [part.split(":") for part in text.split(",")]
        points = [(float(t), float(deg)) for t, deg in pairs]
    except ValueError:
        raise InputError(f"--heading-goal {text!r}: expected DEG or T:DEG,T:DEG,... (seconds:degrees)") from None
    # checked here: a NaN goal reached the simulation, which then blamed PyBullet's state
    if any(not (math.isfinite(t) and math.isfinite(d)) or t < 0 for t, d in points):
        raise InputError(f"--heading-goal {text!r}: degrees must be finite and times ≥ 0")
    return (constant_heading(points[0][1]) if ":" not in text else heading_schedule(points)), text


def _parse_pivot(text: str):
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise InputError(f"--pivot {text!r}: expected X,Y in metres") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InputError("--pivot must be finite")
    return x, y


def _policy_targets(path: Path, s_frontal: float, s_lateral: float, explicit: dict[str, float], adapt: bool):
    """The policy's parameters at the slopes (explicit --param values win) with its task's
    controller values, the controller values alone (what the defaults walk with), and, when
    adapting, the function of the faced slopes the episode re-queries."""
    from f3l_cli.runs.export import open_policy
    from f3l_cli.sim.defaults import DEFAULTS

    pol = open_policy(path)
    if set(pol.states) != {"s_frontal", "s_lateral"} or not set(pol.parameters) <= set(DEFAULTS):
        raise InputError(f"{path}: not a walking policy (it maps {', '.join(pol.states)} to "
                         f"{', '.join(pol.parameters)})")
    bounds = dict(zip(pol.states, pol.space))
    # the controller values its task walked with (its `controller` option), beneath --param's
    explicit = {**pol.task_options.get("controller", {}), **explicit}

    def at(sf: float, sl: float) -> dict[str, float]:
        state = {name: min(max(v, bounds[name][0]), bounds[name][1])
                 for name, v in (("s_frontal", sf), ("s_lateral", sl))}
        return {**pol.parameters_at(state), **explicit}
    return at(s_frontal, s_lateral), explicit, (at if adapt else None)


def _policy_engine(path: Path) -> str:
    """The physics engine a policy learned on (its task's ``engine`` option; PyBullet's before
    the option existed)."""
    from f3l_cli.runs.export import open_policy

    return str(open_policy(path).task_options.get("engine", described("engine")[0]))


class _Terminated(KeyboardInterrupt):
    """SIGTERM during a walk: it stops the walk as Ctrl-C does, so the recording is closed, not torn."""


class _Stops:
    """Ctrl-C and SIGTERM during a walk, held back while the recorder writes: an exception raised
    inside the MCAP writer can leave its chunk half built (the likely cause of a recording without
    its end, seen once in a loaded CI run). A signal that arrives there is raised as soon as the
    write has returned. (A run's ``StopSignals`` only sets a flag that the runner polls between
    batches; a walk polls nothing, so elsewhere the stop is raised at once, as before.)"""

    def __init__(self) -> None:
        self.writing = False
        self.pending: KeyboardInterrupt | None = None

    def handler(self, signum, frame) -> None:
        stop = _Terminated() if signum == signal.SIGTERM else KeyboardInterrupt()
        if self.writing:
            self.pending = stop
        else:
            raise stop

    def guarded(self, write):
        """``write`` with the stop signals held back while it runs."""
        def call(*args) -> None:
            self.writing = True
            try:
                write(*args)
            finally:
                self.writing = False
            if self.pending is not None:
                raise self.pending
        return call


def _real_time(inner, dt: float):
    """An on_step callback that sleeps so the GUI shows the walk at real-time pace."""
    import time

    deadline = [time.perf_counter()]

    def paced(sample) -> None:
        if inner is not None:
            inner(sample)
        deadline[0] += dt
        time.sleep(max(0.0, deadline[0] - time.perf_counter()))
    return paced


def _has_display() -> bool:
    return sys.platform != "linux" or bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def _cost_line(summary: dict) -> str:
    if abs(summary["duration_s"] - 100.0) < 1e-9:
        return f"cost {summary['cost']:.4g}"
    return (f"cost {summary['cost']:.4g} (the thesis': it assumes 100 s, and this episode lasts "
            f"{summary['duration_s']:g} s), normalized cost {summary['normalized_cost']:.4g} (rewards scaled "
            "to 100 s: compare this one across lengths)")


def _summary(result, duration: float) -> dict:
    out = result.summary()
    out["normalized_cost"] = result.scored(normalized=True)
    out["duration_s"] = duration
    out["cost_note"] = COST_NOTE
    return out


def plot_walk(walks: list, path: Path, *, title: str, pivot=None) -> None:
    """The torso's ground track (Figs. 5.14, 5.15, 5.18) and the heading against its goal, for
    one or more (label, result) walks side by side."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.5))
    for label, result in walks:
        fell = f", fell at {result.fall_time:.1f} s" if result.fell else ""
        normalized = result.scored(normalized=True)
        cost = f"cost {result.cost:.3g}" + (f" (normalized {normalized:.3g})" if normalized != result.cost else "")
        line, = ax.plot(result.track[:, 0], result.track[:, 1], lw=1.2, label=f"{label}: {cost}{fell}")
        ax.plot(*result.track[-1], "x" if result.fell else "s", color=line.get_color())
        bx.plot(result.times, [math.degrees(h) for h in result.headings], color=line.get_color(),
                label=f"{label}: heading θ")
        bx.plot(result.times, result.a_turn, ":", color=line.get_color(), label=f"{label}: A_turn (deg)")
    result = walks[0][1]
    ax.plot(*result.track[0], "go", label="start")
    if pivot is not None:
        ax.plot(*pivot, "k+", ms=12, label="pivot")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m, intended direction at 0°)")
    ax.set_ylabel("y (m, left)")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    # the goal drawn on the heading's branch (θ + wrapped error), so a pivot's goal does not jump by 360°
    goal = [math.degrees(h + math.remainder(g - h, 2 * math.pi)) for h, g in zip(result.headings, result.goals)]
    bx.plot(result.times, goal, "k--", lw=0.8, label="goal θ_goal")
    bx.set_xlabel("time (s)")
    bx.set_ylabel("degrees")
    bx.legend(loc="best", fontsize=8)
    bx.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def walk(
    s_frontal: float = _option("s_frontal"),
    s_lateral: float = _option("s_lateral"),
    duration: Optional[float] = _option("duration_s", "The thesis' cost assumes 100 s; the summary's "
                                        "normalized_cost compares across lengths."),
    fade: float = _option("fade_s"),
    hold: float = _option("hold_s"),
    param: list[str] = typer.Option([], "--param", metavar="NAME=VALUE",
                                    help="Absolute target of a controller parameter (repeatable)."),
    policy: Optional[Path] = typer.Option(None, "--policy",
                                          help="A policy file (`f3l export`), a run directory or a shipped policy's "
                                               "name: its parameters at the episode's slopes (--param still wins)."),
    adapt: Optional[bool] = typer.Option(None, "--adapt/--no-adapt",
                                         help="With --policy: re-query it with the slopes the robot faces as it turns "
                                              "(default: on with --pivot)."),
    compare: bool = typer.Option(False, "--compare",
                                 help="With --policy: also walk the defaults; one plot with both, their summary under "
                                      "'defaults' in the JSON."),
    no_direction_feedback: bool = typer.Option(False, "--no-direction-feedback", help="Switch off the direction feedback."),
    no_ankle_feedback: bool = typer.Option(False, "--no-ankle-feedback", help="Switch off ankle pitch and roll feedback."),
    heading_goal: Optional[str] = typer.Option(None, "--heading-goal",
                                               help="Goal heading in degrees, or a schedule T:DEG,T:DEG,..."),
    pivot: Optional[str] = typer.Option(None, "--pivot", help="X,Y: walk around this point, keeping it on the left (Fig. 5.18)."),
    engine: Optional[str] = typer.Option(None, FLAGS["engine"], help=f"{described('engine')[1]} Default: with "
                                         f"--policy, the engine it learned on; else {described('engine')[0]}."),
    physics_hz: float = _option("physics_hz"),
    solver_iterations: int = _option("solver_iterations"),
    full_body: bool = typer.Option(False, "--full-body", help="Servo the arms and head too (20 joints; slower)."),
    servo_noise: float = _option("noise.servo_rad"),
    imu_noise: float = _option("noise.imu_rad"),
    noise_seed: int = _option("noise.seed"),
    gui: bool = _option("gui", "Runs at real time; PyBullet only."),
    record: Optional[Path] = typer.Option(None, "--record", help="Write MCAP telemetry (Foxglove) here."),
    plot: Optional[Path] = typer.Option(None, "--plot", help="Write the trajectory plot (PNG) here."),
    json_path: Optional[Path] = typer.Option(None, "--json", help="Write the summary JSON here (it also goes to stdout)."),
) -> None:
    """Walk one episode and report: fell, fall_time, distance_forward, heading error, cost (the thesis'
    and normalized), speed."""
    from dataclasses import replace

    from f3l_cli.runs.rundir import check_output
    from f3l_cli.sim import episode
    from f3l_cli.sim.feedback import FeedbackSwitches
    from f3l_cli.sim.model import URDF_FULL, URDF_RIGID_UPPER

    if engine is None:
        engine = _policy_engine(policy) if policy is not None else described("engine")[0]
    with named_as(FLAGS):  # the settings' checks, before anything else
        config = episode.EpisodeConfig(
            s_frontal=s_frontal, s_lateral=s_lateral, fade_s=fade, hold_s=hold, duration_s=duration,
            switches=FeedbackSwitches(ankle_pitch=not no_ankle_feedback, ankle_roll=not no_ankle_feedback,
                                      direction=not no_direction_feedback),
            physics_hz=physics_hz, solver_iterations=solver_iterations, rigid_upper=not full_body, gui=gui,
            engine=engine, noise=episode.Noise(imu_rad=imu_noise, servo_rad=servo_noise, seed=noise_seed))
    if gui and not _has_display():
        raise InputError("--gui needs a display, and none is set (DISPLAY is empty); record telemetry with "
                         "--record and open it in Foxglove instead")
    if heading_goal is not None and pivot is not None:
        raise InputError("give --heading-goal or --pivot, not both")
    if plot is not None and plot.suffix.lower() not in (".png", ".pdf", ".svg"):
        raise InputError(f"--plot {plot}: the plot is written as PNG, PDF or SVG; name it .png, .pdf or .svg")
    named = [(flag, out) for flag, out in (("--record", record), ("--plot", plot), ("--json", json_path)) if out]
    if len({out.resolve() for _, out in named}) < len(named):
        raise InputError("--record, --plot and --json must name different files")
    for flag, out in named:
        check_output(out, flag)
    if adapt and policy is None:
        raise InputError("--adapt needs --policy")
    if compare and policy is None:
        raise InputError("--compare needs --policy (it walks the policy and the defaults)")
    explicit = _parse_params(param)
    with named_as(FLAGS):  # --param's names and values, before a policy loads
        config = replace(config, params=explicit)
    targets, adapt_fn = dict(explicit), None
    if policy is not None:
        targets, explicit, adapt_fn = _policy_targets(policy, s_frontal, s_lateral, explicit,
                                                      adapt if adapt is not None else pivot is not None)

    goal_fn, goal_text = None, "0"
    if heading_goal is not None:
        goal_fn, goal_text = _parse_heading(heading_goal)
    pivot_xy = _parse_pivot(pivot) if pivot is not None else None
    if pivot_xy is not None:
        goal_fn, goal_text = episode.around_pivot(pivot_xy), f"pivot {pivot}"
    config = replace(config, params=targets, adapt=adapt_fn, heading_goal=goal_fn)

    recorder = None
    stops = _Stops()
    on_step = None
    if record is not None:
        from f3l_cli.sim.telemetry import WalkRecorder

        recorder = WalkRecorder(record, urdf=URDF_FULL if full_body else URDF_RIGID_UPPER, settings={
            "s_frontal": s_frontal, "s_lateral": s_lateral, "fade_s": fade, "hold_s": hold,
            "duration_s": config.duration, "params": json.dumps(config.params), "heading_goal": goal_text,
            "policy": str(policy) if policy else "", "adapt": str(adapt_fn is not None),
            "engine": engine, "physics_hz": physics_hz, "solver_iterations": solver_iterations}, config=config)
        on_step = stops.guarded(recorder.record)
    if gui:
        on_step = _real_time(on_step, episode.CONTROL_DT)
    reached = config.fade_fraction(config.duration)
    if reached < 1.0 and (s_frontal or s_lateral or config.params or adapt_fn):  # something fades, not all the way
        typer.echo(f"warning: the episode ends at {config.duration:g} s, before the {fade:g} s fade does: the "
                   f"slope and the parameters reach {reached:.0%} of their targets (give --fade ≤ --duration)",
                   err=True)
    typer.echo(f"walking {config.duration:g} s (s_frontal {s_frontal:+.3f}, s_lateral {s_lateral:+.3f}) ...", err=True)
    sigterm, sigint = signal.signal(signal.SIGTERM, stops.handler), signal.signal(signal.SIGINT, stops.handler)
    try:
        result = episode.walk(config, on_step=on_step)
        summary = _summary(result, config.duration)
        if recorder is not None:
            stops.guarded(recorder.result)(summary)
        walks = [("policy" if policy else "walk", result)]
        if compare:
            typer.echo("walking the same episode with the defaults ...", err=True)
            defaults = episode.walk(replace(config, params=dict(explicit), adapt=None))
            walks.append(("defaults", defaults))
    except KeyboardInterrupt as stop:
        kept = f"; {record} holds the walk up to the stop" if record is not None else ""
        raise Interrupted(f"walk stopped by {'SIGTERM' if isinstance(stop, _Terminated) else 'Ctrl-C'}{kept}") from None
    finally:
        signal.signal(signal.SIGTERM, sigterm)
        signal.signal(signal.SIGINT, sigint)
        if recorder is not None:
            recorder.close()
    summary.update({"s_frontal": s_frontal, "s_lateral": s_lateral, "fade_s": fade, "hold_s": hold,
                    "faded_fraction": reached, "heading_goal": goal_text,
                    "params": config.params, "policy": str(policy) if policy else None,
                    "adapt": adapt_fn is not None, "ankle_feedback": not no_ankle_feedback,
                    "direction_feedback": not no_direction_feedback, "engine": engine, "physics_hz": physics_hz,
                    "solver_iterations": solver_iterations,
                    "noise": {"servo_rad": servo_noise, "imu_rad": imu_noise, "seed": noise_seed}})
    if compare:
        summary["defaults"] = _summary(walks[1][1], config.duration)
    outputs = {k: str(v) for k, v in (("json", json_path), ("plot", plot), ("record", record)) if v is not None}
    summary["outputs"] = outputs
    text = json.dumps(summary, indent=2)
    # the summary first: a plot that fails to write cannot take it with it
    sys.stdout.write(text + "\n")
    sys.stdout.flush()
    if json_path is not None:
        json_path.write_text(text + "\n")
    typer.echo(f"{'fell at %.2f s' % result.fall_time if result.fell else 'no fall'}; "
               f"{result.distance_forward:.2f} m forward; {_cost_line(summary)}; "
               f"{summary['speed_factor']:.1f}x real time", err=True)
    if plot is not None:
        title = f"s_frontal {s_frontal:+.3f}, s_lateral {s_lateral:+.3f}, goal {goal_text}"
        plot_walk(walks, plot, title=title, pivot=pivot_xy)


def register(app: typer.Typer) -> None:
    app.command("walk")(walk)
