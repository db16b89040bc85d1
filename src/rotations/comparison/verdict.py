"""The verdict table, built from measurements and counts by stated rules.

Nothing in the table is typed: each row applies a rule (written in the row) to numbers that the
comparison measured or counted, or to a structural fact stated here with its reason. A timing
decides a row only through an *interval*: the 95 % bootstrap interval (over the interleaved
repeats, resampled in pairs) of the ratio of the two candidates' fast times, the 20th percentile
of each one's samples (load only ever adds time, so a low quantile is what the candidate costs
when undisturbed; :meth:`SideBySide.ratio_interval`). A representation wins only when the whole
interval lies beyond the threshold (default :data:`THRESHOLD`); when the interval straddles the
threshold, or lies below it, the row is a tie. All timings are of compiled kernels written with
the same care for every representation: those of :mod:`.kernels` (the comparison chapter's
suite), of :mod:`._integration_kernels` (the "integrate angular velocity" row: the kinematics
chapter's exact zeroth-order-hold integrators, :func:`.integration.verdict_measurements`) and of
:mod:`rotations._estimation_kernels` (the "estimate from measurements" and "average" rows:
:func:`.estimation.estimate_measurements` and :func:`.estimation.average_measurements`). Every
timing row reads the interleaved per-repeat samples of its measurement, so one rule decides them
all. The "store" row is decided by structure, from the parametrization table of
:func:`.parametrizations.table`.

Adding a row
------------
A row is a :class:`Task`: a name, a ``measure(ctx)`` function returning the numbers the row needs
(a mapping; :class:`Context` gives the configuration, the seed and a per-run cache so that rows
can share one expensive measurement), and a ``decide(measured, threshold)`` function returning a
:class:`VerdictRow`. Timing rows should decide with :func:`timing_row`, so that every row obeys
the same interval rule. A module elsewhere (the kinematics or estimation comparison, say) defines
its two functions and the lead appends ``Task("...", measure, decide)`` to :data:`TASKS`;
:func:`collect_measurements` and :func:`build_verdict` take any sequence of tasks.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from .timing import SideBySide

__all__ = [
    "FULL",
    "LIGHT",
    "NAMED_AXIS_ANGLES",
    "SINGULAR_SETS",
    "TASKS",
    "THRESHOLD",
    "Config",
    "Context",
    "Task",
    "VerdictRow",
    "best_three",
    "build_verdict",
    "collect_measurements",
    "continuous",
    "decide_interval",
    "timing_row",
    "winners",
]

#: A timing ratio decides a row only when its whole interval lies beyond this factor. It is a
#: choice: a smaller factor decides more rows and lets a row flip between builds when its ratio
#: sits near the factor. On the (shared, loaded) machine the book was written on, the compiled
#: ratios of the timing rows came out near 1, 1.2-1.3, 1.5, 2.2 and 1000 from run to run; the
#: factor sits between the interpolation ratio (about 1.5) and the composition ratio (about
#: 2.2, what memory traffic predicts), some 15 % from each.
THRESHOLD = 1.75

#: Confidence level of the bootstrap interval that decides a timing row.
LEVEL = 0.95

#: Whether every number of a representation is an angle about a named axis (a fact of the
#: representation, not a measurement): what a person reads off an instrument or types in a field.
NAMED_AXIS_ANGLES = {
    "matrix": False,
    "quaternion": False,
    "Euler angles": True,
    "axis-angle": False,
    "rotation vector": False,
}

#: The singular set of each representation, a structural fact (None: it has none). No
#: three-parameter description of the rotations is both global and non-singular (Stuelpnagel
#: 1964), so every three-number representation has one; the chapters measure each.
SINGULAR_SETS = {
    "matrix": None,
    "quaternion": None,
    "Euler angles": "gimbal lock (middle angle at ±π/2 for ZYX): the angle map loses rank",
    "axis-angle": "the identity (angle 0), where the axis is undefined",
    "rotation vector": (
        "the half turn |r| = π, where the principal ball jumps from πu to −πu; past it, the "
        "exponential map's differential is singular at |r| = 2π"
    ),
}

_SHORT = {
    "quaternion (divide by norm)": "quaternion",
    "slerp": "quaternion",
    "matrix geodesic": "matrix",
}


@dataclass(frozen=True)
class Config:
    """Sizes of one run of the comparison.

    Attributes
    ----------
    n_large : int
        Batch size of the compiled timings (the jobs bound by trigonometric calls use a tenth,
        the SVD a hundredth: :data:`rotations.comparison.timing.SMALLER`).
    repeats : int
        Interleaved repeats of each timing.
    min_time : float
        Seconds each timed sample lasts at least (short calls are repeated within a sample).
    renorm_every : int
        Renormalisation cadence of the integration step and the drift chains.
    drift_steps : int
        Steps of the drift chains.
    interp_pairs : int
        Random pairs of the interpolation comparison.
    group_samples : int
        Random rotations of the group sweep.
    storage_n : int
        Rotations in the storage arrays.
    integration_steps : int
        Steps of the integrator timing (:func:`.integration.cost_accuracy`, exact schemes).
    gyro_seconds : float
        Simulated seconds of the gyroscope run (:func:`.integration.gyro_drift`).
    wahba_problems : int
        Wahba problems per timed call (:func:`.estimation.wahba_cost`), and per noise level of
        the accuracy measurement.
    average_sets : int
        Sets of rotations per timed call of the averaging (:func:`.estimation.averaging_cost`).
    stream_repeats : int
        Interleaved repeats of the timings of those three rows (integration, estimation,
        averaging): each of their samples lasts about ``min_time``, so many repeats cost little
        (about a second for all three) and narrow the interval; the rule is the same.
    """

    n_large: int = 10**6
    repeats: int = 31
    min_time: float = 1e-3
    renorm_every: int = 100
    drift_steps: int = 10**5
    interp_pairs: int = 200
    group_samples: int = 4000
    storage_n: int = 10**6
    integration_steps: int = 2_000
    gyro_seconds: float = 600.0
    wahba_problems: int = 2000
    average_sets: int = 500
    stream_repeats: int = 121


#: The comparison chapter's configuration.
FULL = Config(repeats=15, drift_steps=5 * 10**4)
#: A lighter configuration (the verdict chapter's): smaller batches, fewer drift steps.
LIGHT = Config(
    n_large=2 * 10**5,
    repeats=41,
    drift_steps=2 * 10**4,
    interp_pairs=100,
    group_samples=2000,
    storage_n=10**4,
    gyro_seconds=60.0,
    wahba_problems=1000,
    average_sets=250,
)


@dataclass(frozen=True)
class VerdictRow:
    """One task of the verdict table.

    Attributes
    ----------
    task : str
    winner : str
        A representation, or ``"tie: A / B"``.
    reason : str
        The measured reason, with its numbers.
    rule : str
        The rule applied.
    """

    task: str
    winner: str
    reason: str
    rule: str


@dataclass
class Context:
    """What a task's ``measure`` function gets: the run's configuration, seed and a cache.

    Attributes
    ----------
    config : Config
    seed : int
    cache : dict
        Shared between the tasks of one :func:`collect_measurements` call; use :meth:`once`.
    """

    config: Config
    seed: int = 0
    cache: dict = field(default_factory=dict)

    def once(self, key: str, compute: Callable[[], Any]) -> Any:
        """``compute()`` the first time ``key`` is asked for in this run, the stored value after."""
        if key not in self.cache:
            self.cache[key] = compute()
        return self.cache[key]

    def compiled(self) -> dict[str, SideBySide]:
        """The compiled timings of the jobs the verdict reads (:func:`~.timing.measure_compiled`),
        run once: every job of the comparison chapter's suite but its bare integration step,
        since the verdict's integration row is the kinematics chapter's integrator comparison."""
        from .timing import COMPILED_GROUPS, measure_compiled

        c = self.config
        groups = tuple(g for g in COMPILED_GROUPS if g != "integration step")
        return self.once(
            "compiled",
            lambda: measure_compiled(
                c.n_large, groups, repeats=c.repeats, seed=self.seed, min_time=c.min_time,
                renorm_every=c.renorm_every,
            ),
        )  # fmt: skip


@dataclass(frozen=True)
class Task:
    """One row of the verdict: how to measure it and how to decide it.

    Attributes
    ----------
    name : str
        The task (the row's first column).
    measure : callable
        ``measure(ctx: Context) -> Mapping``: the numbers the row needs.
    decide : callable
        ``decide(measured: Mapping, threshold: float) -> VerdictRow``.
    """

    name: str
    measure: Callable[[Context], Mapping]
    decide: Callable[[Mapping, float], VerdictRow]


def _g(x: float) -> str:
    return f"{x:.3g}"


def decide_interval(low: float, high: float, threshold: float) -> str:
    """``"win"`` when ``[low, high]`` (a slower/faster ratio) lies wholly above ``threshold``,
    ``"tie"`` otherwise (it straddles the threshold or lies below it)."""
    if not low <= high:
        raise ValueError(f"interval: expected low <= high, got [{low}, {high}]")
    return "win" if low > threshold else "tie"


def timing_row(
    task: str,
    result: SideBySide,
    candidates: Mapping[str, str],
    threshold: float,
    rule: str,
    note: str = "",
) -> VerdictRow:
    """Decide a row from compiled timings by the interval rule.

    Parameters
    ----------
    task : str
        The row's task.
    result : SideBySide
        Timings of the candidates, side by side.
    candidates : mapping
        Representation to the name of its candidate in ``result`` (at least two).
    threshold : float
        The factor the interval must clear.
    rule : str
        The rule as the table states it (the threshold is appended).
    note : str
        Appended to the reason.

    Returns
    -------
    VerdictRow
        The fastest representation (by fast time) when the interval of the runner-up's time
        over its time lies wholly above ``threshold``; otherwise ``"tie: A / B"``, the two named
        in the order of ``candidates`` (so that a tie reads the same whichever was faster).
    """
    if len(candidates) < 2:
        raise ValueError(f"candidates: need at least two representations, got {list(candidates)}")
    ranked = sorted(candidates, key=lambda r: result.fast(candidates[r]))
    best, runner = ranked[0], ranked[1]
    med, low, high = result.ratio_interval(candidates[runner], candidates[best], LEVEL)
    won = decide_interval(low, high, threshold) == "win"

    def named(rep: str) -> str:
        return rep if candidates[rep] == rep else f"{rep} ({candidates[rep]})"

    reason = (
        f"{named(runner)} / {named(best)} time ratio "
        f"{_g(med)} (fastest fifth of {result.repeats} interleaved repeats; {100 * LEVEL:.0f}% "
        f"bootstrap interval [{_g(low)}, {_g(high)}]) at N = {result.n:,}"
    ) + (f"; {note}" if note else "")
    pair = [r for r in candidates if r in (best, runner)]  # in the caller's order, not by time
    return VerdictRow(
        task,
        best if won else "tie: " + " / ".join(pair),
        reason,
        f"{rule}: the faster wins if the interval of the ratio lies wholly above {threshold:g}x",
    )


# --- the rows ---------------------------------------------------------------------------------


#: Names of :func:`.parametrizations.table` rows in the verdict's vocabulary.
_TABLE_NAMES = {"rotation matrix": "matrix", "Euler ZYX": "Euler angles",
                "Cayley (S = [g]x)": "Cayley"}  # fmt: skip


def _measure_store(ctx: Context) -> dict:
    from .counts import decode_counts
    from .parametrizations import table
    from .storage import storage_table

    store = storage_table(ctx.config.storage_n, seed=ctx.seed)
    stored = {r["representation"]: r["numbers"] for r in store}
    reps: dict[str, dict] = {}
    for r in ctx.once("parametrizations", table):
        name = _TABLE_NAMES.get(r["representation"], r["representation"])
        reps[name] = {
            "numbers": r["numbers"],
            "singular": r["singular"],
            "jumps": r["jumps"],
            "singular set": r["singular set"],
            "cut": r["cut"],
            "compose closed form": r["compose closed form"],
            "ops to and from a quaternion": r["to quaternion"] + r["from quaternion"],
        }
    # Axis-angle is not a parametrization of the table (its four numbers are constrained); its
    # singular set is structural (SINGULAR_SETS).
    reps["axis-angle"] = {
        "numbers": stored["axis-angle"],
        "singular": SINGULAR_SETS["axis-angle"] is not None,
        "jumps": False,
        "singular set": SINGULAR_SETS["axis-angle"],
        "cut": "-",
        "compose closed form": False,
        "ops to and from a quaternion": None,
    }
    for k, n in stored.items():  # the arrays hold as many numbers as the table says
        if reps[k]["numbers"] != n:
            raise ValueError(f"store: {k} stores {n} numbers per rotation, the table says "
                             f"{reps[k]['numbers']}")  # fmt: skip
    return {"reps": reps, "decode": decode_counts(), "stored": stored}


def continuous(rep: Mapping) -> bool:
    """Whether a representation is global and continuous: no singular set and no jump of its
    stored values (a value that must jump to stay bounded, as the MRP's shadow switch or the
    principal rotation vector, is not continuous; Stuelpnagel 1964: no three numbers are both)."""
    return not rep["singular"] and not rep["jumps"]


def best_three(reps: Mapping[str, Mapping]) -> str | None:
    """The best three-number choice: no singular set in its range, then closed-form
    composition, then fewest operations to and from a quaternion (None if none qualifies)."""
    ok = [k for k, v in reps.items() if v["numbers"] == 3 and not v["singular"]]
    if not ok:
        return None
    return min(ok, key=lambda k: (not reps[k]["compose closed form"],
                                  reps[k]["ops to and from a quaternion"]))  # fmt: skip


def _decide_store(m: Mapping, t: float) -> VerdictRow:
    reps, decode = m["reps"], m["decode"]
    good = [k for k in reps if continuous(reps[k])]
    fewest = min(reps[k]["numbers"] for k in good)
    best = [k for k in good if reps[k]["numbers"] == fewest]
    winner = best[0] if len(best) == 1 else "tie: " + " / ".join(best)
    parts = [
        f"{k}: {reps[k]['numbers']} numbers, no singular set and no jump"
        + (f", decoding into a matrix {decode[k]['arithmetic']} operations and "
           f"{decode[k]['trig']} trigonometric calls" if k in decode else "")
        for k in sorted(good, key=lambda k: reps[k]["numbers"])
    ]  # fmt: skip

    def why(k: str) -> str:
        v = reps[k]
        return "singular at " + v["singular set"] if v["singular"] else "jumps at " + v["cut"]

    three = [k for k in reps if reps[k]["numbers"] == 3]
    parts.append("every three-number rival is singular or jumps: "
                 + "; ".join(f"{k} ({why(k)})" for k in three))  # fmt: skip
    b3 = best_three(reps)
    if b3 is not None:
        v = reps[b3]
        parts.append(
            f"best three-number choice {b3} (no singular set in its range, composition "
            f"{'closed-form' if v['compose closed form'] else 'not closed-form'}, "
            f"{v['ops to and from a quaternion']} operations to and from a quaternion)"
        )
    others = [k for k in reps if k not in good and k not in three]
    if others:
        parts.append("also singular: " + ", ".join(f"{k} ({reps[k]['numbers']} numbers)"
                                                   for k in others))  # fmt: skip
    return VerdictRow(
        "store",
        winner,
        "; ".join(parts),
        "fewest numbers among the global, continuous representations (no singular set and no "
        "jump of the stored values); best three-number choice: no singular set in its range, "
        "then closed-form composition, then fewest operations to and from a quaternion",
    )


def _measure_compiled_job(job: str) -> Callable[[Context], dict]:
    def measure(ctx: Context) -> dict:
        return {"result": ctx.compiled()[job]}

    return measure


def _decide_compose(m: Mapping, t: float) -> VerdictRow:
    res, euler = m["result"], m["euler"]
    e_best = min(
        ("Euler angles, through matrices", "Euler angles, through quaternions"),
        key=euler.fast,
    )
    note = (
        f"Euler angles, composed the cheaper way ({e_best.split(', ')[1]}), "
        f"{_g(euler.fast(e_best) / euler.fast('matrix'))}x the matrix product"
    )
    return timing_row(
        "compose",
        res,
        {"quaternion": "quaternion", "matrix": "matrix"},
        t,
        "fastest compiled composition of two batches of rotations",
        note,
    )


def _measure_compose(ctx: Context) -> dict:
    c = ctx.compiled()
    return {"result": c["compose"], "euler": c["compose Euler angles"]}


#: The candidates of the row "rotate many points": each representation its cheapest way for many
#: points, so the quaternion is converted to a matrix once (the per-point formula is reported).
ROTATE_MANY_CANDIDATES = {"matrix": "matrix", "quaternion": "quaternion, convert once"}


def _decide_rotate_many(m: Mapping, t: float) -> VerdictRow:
    res = m["result"]
    per_point = res.fast("quaternion, per point") / res.fast("matrix")
    return timing_row(
        "rotate many points",
        res,
        ROTATE_MANY_CANDIDATES,
        t,
        "one rotation applied to N points, each representation its cheapest way",
        f"the per-point quaternion formula {_g(per_point)}x the matrix",
    )


def _decide_rotate_each(m: Mapping, t: float) -> VerdictRow:
    res = m["result"]
    best_q = min(("quaternion, per point", "quaternion, convert each"), key=res.fast)
    return timing_row(
        "rotate one vector by each of many rotations",
        res,
        {"matrix": "matrix", "quaternion": best_q},
        t,
        "N rotations, one vector each, each representation its cheapest way",
    )


#: A repair is exact when it leaves the constraint met and the nearest rotation to within these.
EXACT_REPAIR = {"after": 1e-12, "moved": 1e-12}


def _decide_renormalise(m: Mapping, t: float) -> VerdictRow:
    quaternion, matrix, errors = m["result"], m["svd"], m["errors"]
    exact = {
        k: v["after"] < EXACT_REPAIR["after"] and v["moved"] < EXACT_REPAIR["moved"]
        for k, v in errors.items()
    }
    inexact = [k for k, ok in exact.items() if not ok]
    note = "; ".join(
        f"{k} is not exact (turns the rotation by {_g(errors[k]['moved'])} rad, leaves a "
        f"constraint error of {_g(errors[k]['after'])}) though it costs "
        f"{_g(quaternion.fast(k) / quaternion.fast('quaternion (divide by norm)'))}x the division"
        for k in inexact
        if k in quaternion.seconds
    )
    if not exact["quaternion (divide by norm)"] or not exact["matrix (SVD)"]:
        raise ValueError(f"errors: the division and the SVD must be exact repairs, got {errors}")
    return timing_row(
        "renormalise",
        matrix,
        {"quaternion": "quaternion (divide by norm)", "matrix": "matrix (SVD)"},
        t,
        f"cheapest exact repair (constraint met to {EXACT_REPAIR['after']:g} and the nearest "
        f"rotation kept to {EXACT_REPAIR['moved']:g} rad) of a slightly perturbed rotation",
        note,
    )


def _measure_renormalise(ctx: Context) -> dict:
    from .drift import renormalisation_errors

    errors = ctx.once("renorm", lambda: renormalisation_errors(2000, seed=ctx.seed))
    c = ctx.compiled()
    return {"result": c["renormalise"], "svd": c["renormalise by SVD"], "errors": errors}


def _decide_interpolate(m: Mapping, t: float) -> VerdictRow:
    res, var, exc = m["result"], m["variation"], m["excess"]
    exact = [k for k in res.seconds if var[k] < 1e-9 and exc[k] < 1e-9]
    inexact = [k for k in res.seconds if k not in exact]
    note = "; ".join(f"{k}: speed varies by {_g(var[k])} of its mean" for k in inexact)
    if len(exact) < 2:
        k = exact[0]
        return VerdictRow(
            "interpolate",
            _SHORT.get(k, k),
            f"{k} is the only exact geodesic interpolant measured; " + note,
            "the cheapest exact geodesic (constant-speed, shortest-path) interpolant",
        )
    row = timing_row(
        "interpolate",
        res,
        {_SHORT.get(k, k): k for k in exact},
        t,
        "the cheapest exact geodesic (constant speed on the shortest path) interpolant",
        note,
    )
    return row


def _measure_interpolate(ctx: Context) -> dict:
    from .path_evenness import geodesic_quality

    q = ctx.once("geodesic", lambda: geodesic_quality(ctx.config.interp_pairs, seed=ctx.seed))
    return {"result": ctx.compiled()["interpolate"], "variation": q["variation"],
            "excess": q["excess"]}  # fmt: skip


def _accuracy_guard(row: VerdictRow, error: Mapping[str, float], t: float) -> VerdictRow:
    """A timing winner whose error exceeds ``t`` times the other's (and rounding) ties instead."""
    if row.winner.startswith("tie"):
        return row
    other = next(k for k in error if k != row.winner)
    if error[row.winner] > t * error[other] + 1e-15:
        return VerdictRow(row.task, "tie: " + " / ".join(error), row.reason, row.rule)
    return row


def _decide_integrate(m: Mapping, t: float) -> VerdictRow:
    err, drift = m["integration_angle_error"], m["integration_drift_float32"]
    q, mx = "quaternion", "matrix"
    note = (
        "exact zeroth-order-hold integrators of the kinematics chapter, "
        f"{m['integration_steps']:,} coning steps: angle errors {_g(err[q])} (quaternion) and "
        f"{_g(err[mx])} (matrix) rad in float64; float32 drift after "
        f"{m['integration_gyro_steps']:,} gyroscope steps {_g(drift[q])} (quaternion) and "
        f"{_g(drift[mx])} (matrix) rad"
    )
    row = timing_row(
        "integrate angular velocity",
        m["integration_timing"],
        {"quaternion": "quaternion", "matrix": "matrix"},
        t,
        "cheaper compiled exact (zeroth-order-hold) integrator, re-projected every step, unless "
        "its float64 angle error on coning motion is more than the threshold times the other's",
        note,
    )
    return _accuracy_guard(row, {k: err[k] for k in ("quaternion", "matrix")}, t)


def _measure_integrate(ctx: Context) -> dict:
    from .integration import cost_accuracy, gyro_drift, verdict_measurements

    c = ctx.config
    cost = ctx.once("integration cost", lambda: cost_accuracy(
        n_steps=c.integration_steps, repeats=c.stream_repeats, min_time=c.min_time,
        methods=("exact",)))  # fmt: skip
    gyro = ctx.once("gyro", lambda: gyro_drift(duration=c.gyro_seconds))
    return verdict_measurements(cost=cost, gyro=gyro)


def _decide_estimate(m: Mapping, t: float) -> VerdictRow:
    res, cand = m["timing"], m["candidates"]
    best_q = min(cand["quaternion"], key=res.fast)
    best_m = min(cand["matrix"], key=res.fast)
    acc = m["accuracy"]
    note = (
        f"{m['what']}; median errors at noise {m['sigma']:g}: {_g(acc['matrix'])} (matrix) and "
        f"{_g(acc['quaternion'])} (quaternion) rad; the solvers' answers differ by at most "
        f"{_g(m['max difference'])} rad"
    )
    row = timing_row(
        "estimate from measurements",
        res,
        {"quaternion": best_q, "matrix": best_m},
        t,
        "cheapest compiled solver of Wahba's problem, each representation its fastest, unless "
        "its median error is more than the threshold times the other's",
        note,
    )
    return _accuracy_guard(row, {k: acc[k] for k in ("quaternion", "matrix")}, t)


def _measure_estimate(ctx: Context) -> dict:
    from .estimation import estimate_measurements, wahba_accuracy, wahba_cost

    c = ctx.config
    cost = wahba_cost(n_problems=c.wahba_problems, repeats=c.stream_repeats, min_time=c.min_time,
                      seed=ctx.seed + 1)  # fmt: skip
    acc = wahba_accuracy(n_problems=c.wahba_problems // 10, seed=ctx.seed, scipy_oracle=False)
    return estimate_measurements(cost, acc, seed=ctx.seed)


def _decide_average(m: Mapping, t: float) -> VerdictRow:
    res, cand, d = m["timing"], m["candidates"], m["distance"]
    failing = {k: v for k, v in d.items() if k not in ("chordal (quaternion)",
                                                        "projected matrix mean")}  # fmt: skip
    note = (
        f"{m['what']}; the two means differ by at most {_g(m['max difference'])} rad; on spread "
        "data, distance from the geodesic mean "
        + ", ".join(f"{k} {_g(v)} rad" for k, v in d.items() if k not in failing)
        + "; the failing averages: "
        + ", ".join(f"{k} {_g(v)} rad" for k, v in failing.items())
    )
    row = timing_row(
        "average",
        res,
        {"quaternion": cand["quaternion"], "matrix": cand["matrix"]},
        t,
        "cheaper compiled chordal mean (quaternion eigenvector or projected matrix sum), unless "
        "its distance from the geodesic mean is more than the threshold times the other's",
        note,
    )
    err = {"quaternion": d["chordal (quaternion)"], "matrix": d["projected matrix mean"]}
    return _accuracy_guard(row, err, t)


def _measure_average(ctx: Context) -> dict:
    from .estimation import average_measurements, averaging_accuracy, averaging_cost

    c = ctx.config
    cost = averaging_cost(n_sets=c.average_sets, repeats=c.stream_repeats, min_time=c.min_time,
                          seed=ctx.seed + 3)  # fmt: skip
    acc = averaging_accuracy(seed=ctx.seed + 2)
    return average_measurements(cost, acc, seed=ctx.seed)


def _measure_person(ctx: Context) -> dict:
    from .singularities import group_sweep

    group = ctx.once("group", lambda: group_sweep(ctx.config.group_samples, seed=ctx.seed))
    return {"ill_fraction": group["Euler angles"]["fraction"], "ill_threshold": 10.0}


def _decide_person(task: str) -> Callable[[Mapping, float], VerdictRow]:
    def decide(m: Mapping, t: float) -> VerdictRow:
        named = [k for k, v in NAMED_AXIS_ANGLES.items() if v]
        winner = named[0] if len(named) == 1 else "tie: " + " / ".join(named)
        if task == "show to a person":
            reason = (
                f"3 numbers, each a turn about a named axis (heading, pitch, bank); reading them "
                f"off is ill-conditioned (condition number above {m['ill_threshold']:g}) for "
                f"{_g(100 * m['ill_fraction'])}% of random attitudes"
            )
            rule = "the only representation whose numbers are angles about named axes"
        else:
            reason = (
                "a person types 3 angles; turning them into a rotation is defined for every "
                "input (the singularity is in reading angles off, not in forming a rotation)"
            )
            rule = "angles about named axes, converted once into the stored representation"
        return VerdictRow(task, winner, reason, rule)

    return decide


#: The rows of the verdict table, in order.
TASKS: tuple[Task, ...] = (
    Task("store", _measure_store, _decide_store),
    Task("compose", _measure_compose, _decide_compose),
    Task("rotate many points", _measure_compiled_job("rotate many points"), _decide_rotate_many),
    Task(
        "rotate one vector by each of many rotations",
        _measure_compiled_job("rotate one vector each"),
        _decide_rotate_each,
    ),
    Task("renormalise", _measure_renormalise, _decide_renormalise),
    Task("interpolate", _measure_interpolate, _decide_interpolate),
    Task("integrate angular velocity", _measure_integrate, _decide_integrate),
    Task("estimate from measurements", _measure_estimate, _decide_estimate),
    Task("average", _measure_average, _decide_average),
    Task("show to a person", _measure_person, _decide_person("show to a person")),
    Task("accept from a person", _measure_person, _decide_person("accept from a person")),
)


def collect_measurements(
    config: Config = LIGHT, seed: int = 0, tasks: Sequence[Task] = TASKS
) -> dict:
    """Run every task's measurement in one configuration.

    Parameters
    ----------
    config : Config
        Sizes (:data:`FULL` or :data:`LIGHT`).
    seed : int
        Seed of every input.
    tasks : sequence of Task
        The rows (default :data:`TASKS`).

    Returns
    -------
    dict
        Task name to its measurements; the shared results under ``"raw"`` (the
        :class:`Context` cache: ``"compiled"``, ``"drift"``, ``"geodesic"``, ``"group"``, ...).
    """
    ctx = Context(config, seed)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out: dict = {task.name: task.measure(ctx) for task in tasks}
    out["raw"] = ctx.cache
    return out


def build_verdict(
    m: Mapping, threshold: float = THRESHOLD, tasks: Sequence[Task] = TASKS
) -> list[VerdictRow]:
    """Apply each task's rule to its measurements.

    Parameters
    ----------
    m : mapping
        As returned by :func:`collect_measurements`.
    threshold : float
        The factor a timing interval must clear.
    tasks : sequence of Task

    Returns
    -------
    list of VerdictRow
        One per task, in order.
    """
    return [task.decide(m[task.name], threshold) for task in tasks]


def winners(rows: Sequence[VerdictRow]) -> dict[str, str]:
    """Task to winner, for comparing two tables."""
    return {r.task: r.winner for r in rows}
