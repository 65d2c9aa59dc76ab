"""The Ranotor axial-piston steam expander: one revolution as the
``expander run`` table, the paper's six cases, sweeps as ``expander
sweep``'s table, sensitivities, tribology load cycles, free running and
optimisation with counterweights as their commands' files. Parameters are the defaults, a TOML file or text, and a
dict of the paths of ``expander params --list`` (``parameter_list()``)."""

from __future__ import annotations

import json
import math
import numbers
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import ParameterError
from ._progress import ProgressArg, progress_for
from ._table import SweepTable, Table

Params = Union[None, str, os.PathLike, Mapping[str, float]]

#: The paper's cases: (speed [rpm], filling angle [deg] or None for no steam).
PAPER_CASES: Tuple[Tuple[float, Optional[float]], ...] = (
    (2000.0, None), (4000.0, None), (6000.0, None), (2000.0, 15.0), (2000.0, 45.0), (2000.0, 90.0))


def _params(params: Params, set: Optional[Mapping[str, float]]) -> Tuple[Optional[str], List[Tuple[str, float]]]:
    """(TOML text or None, path settings)."""
    text = None
    sets: Dict[str, float] = {}
    if isinstance(params, Mapping):
        sets.update(params)
    elif isinstance(params, (str, os.PathLike)):
        p = os.fspath(params)
        if "\n" in p or "=" in p:
            text = p
        else:
            with open(p, encoding="utf-8") as f:
                text = f.read()
    elif params is not None:
        raise TypeError("params must be None, a dict of parameter paths, a TOML file's path or its text; got %s"
                        % type(params).__name__)
    if set is not None:
        if not isinstance(set, Mapping):
            raise TypeError("set must be a dict of parameter paths to values, got %s" % type(set).__name__)
        sets.update(set)
    out = []
    for path, value in sets.items():
        if not isinstance(path, str):
            raise TypeError("a parameter path must be a string, got %s" % type(path).__name__)
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise TypeError("parameter `%s` must be a number, got %s" % (path, type(value).__name__))
        out.append((path, float(value)))
    return text, out


def parameters(params: Params = None, set: Optional[Mapping[str, float]] = None) -> str:
    """The parameter set as TOML text (validated): the file of ``expander params --out``."""
    text, sets = _params(params, set)
    return _native.expander_params(text, sets)


def parameter_list() -> List[Dict[str, Any]]:
    """Every parameter path with its unit, default, kind and limits (``expander params --list``)."""
    return [{"path": p, "unit": u, "default": d, "kind": k, "limits": lim}
            for (p, u, d, k, lim) in _native.expander_parameter_list()]


def _opt_number(what: str, x: Any) -> Optional[float]:
    if x is None:
        return None
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        raise TypeError("%s must be a number, got %s" % (what, type(x).__name__))
    return float(x)


def run(rpm: Optional[float] = None, fill: Optional[float] = None, params: Params = None,
        set: Optional[Mapping[str, float]] = None, steps: Optional[int] = None, no_steam: Optional[bool] = None,
        progress: ProgressArg = None) -> Table:
    """One shaft revolution of inverse dynamics at ``rpm`` with steam
    filling ``fill`` [deg] (None: no steam, as ``--no-steam``), ``steps`` steps
    from phi = 0: the table of ``expander run`` (``n{rpm}_...csv``), its
    summary (peaks, means, work balance) in ``facts``."""
    if steps is not None and (isinstance(steps, bool) or not isinstance(steps, numbers.Integral)):
        raise TypeError("steps must be an integer, got %s" % type(steps).__name__)
    text, sets = _params(params, set)
    rpm_f = _opt_number("rpm", rpm)
    fill_f = _opt_number("fill", fill)
    if no_steam is None:
        no_steam = fill_f is None
    with progress_for("expander revolution", progress) as p:
        name, columns, values, summary = _native.expander_run(text, sets, rpm_f, fill_f, bool(no_steam), steps, p)
    return Table(name, "revolution", columns, values, json.loads(summary))


def paper(params: Params = None, set: Optional[Mapping[str, float]] = None, steps: Optional[int] = None,
          progress: ProgressArg = None) -> Dict[str, Table]:
    """The paper's six cases (no steam at 2000, 4000, 6000 rpm; filling 15,
    45, 90 deg at 2000 rpm), by case name (``n2000_no_steam``, ...)."""
    out = {}
    for rpm, fill in PAPER_CASES:
        t = run(rpm, fill, params=params, set=set, steps=steps, progress=progress)
        out[t.name] = t
    return out


def _axis(path: str, spec: Any) -> str:
    """One ``--vary`` argument from a dict entry: a list of values, a
    (low, high, count) range, or the command line's own text."""
    if isinstance(spec, str):
        return "%s=%s" % (path, spec)
    if isinstance(spec, tuple) and len(spec) == 3:
        lo, hi, n = spec
        if isinstance(n, bool) or not isinstance(n, numbers.Integral):
            raise TypeError("the count of a range of `%s` must be an integer" % path)
        return "%s=%r:%r:%d" % (path, float(_opt_number(path, lo)), float(_opt_number(path, hi)), int(n))
    if isinstance(spec, (list, tuple)) or hasattr(spec, "tolist"):
        values = list(spec.tolist() if hasattr(spec, "tolist") else spec)
        if not values:
            raise ParameterError("`%s`: no values to vary" % path)
        return "%s=%s" % (path, ",".join(repr(float(_opt_number(path, v))) for v in values))
    if isinstance(spec, numbers.Real) and not isinstance(spec, bool):
        return "%s=%r" % (path, float(spec))
    raise TypeError("the values of `%s` must be a list, a (low, high, count) range or text; got %s"
                    % (path, type(spec).__name__))


def sweep(vary: Mapping[str, Any], params: Params = None, set: Optional[Mapping[str, float]] = None,
          steps: Optional[int] = None, samples: Optional[int] = None, seed: int = 0,
          threads: Optional[int] = None, progress: ProgressArg = None) -> SweepTable:
    """Runs every case of a grid (or ``samples`` Latin-hypercube points) of
    the varied paths in parallel: ``expander sweep``'s table, one row per
    case. ``vary`` maps a parameter path to a list of values, a (low, high,
    count) range, or the ``--vary`` text (``"1000:6000:11"``)."""
    if not isinstance(vary, Mapping):
        raise TypeError("vary must be a dict of parameter paths, got %s" % type(vary).__name__)
    args = [_axis(p, s) for p, s in vary.items()]
    text, sets = _params(params, set)
    with progress_for("expander sweep (cases)", progress) as p:
        columns, rows = _native.expander_sweep(args, text, sets, steps, samples, seed, threads, p)
    return SweepTable(columns, rows)


class Study:
    """The tables and summary of one study: ``tables`` by the name of the
    command's CSV file without ``.csv`` (each a :class:`Table`), ``summary``
    its JSON file as a dict."""

    def __init__(self, tables: Dict[str, Table], summary: Dict[str, Any]) -> None:
        self.tables = tables
        self.summary = summary

    def __getitem__(self, name: str) -> Table:
        try:
            return self.tables[name]
        except KeyError:
            raise KeyError("no table '%s'; tables are: %s" % (name, ", ".join(self.tables))) from None

    def __repr__(self) -> str:
        return "<Study: %s>" % ", ".join(self.tables)


def _case(rpm: Any, fill: Any, no_steam: Optional[bool], steps: Any) -> Tuple[Optional[float], Optional[float], bool]:
    if steps is not None and (isinstance(steps, bool) or not isinstance(steps, numbers.Integral)):
        raise TypeError("steps must be an integer, got %s" % type(steps).__name__)
    rpm_f = _opt_number("rpm", rpm)
    fill_f = _opt_number("fill", fill)
    if no_steam is None:
        no_steam = fill_f is None
    return rpm_f, fill_f, bool(no_steam)


def sensitivity(rpm: Optional[float] = None, fill: Optional[float] = None, params: Params = None,
                set: Optional[Mapping[str, float]] = None, steps: Optional[int] = None,
                no_steam: Optional[bool] = None, wrt: Optional[Sequence[str]] = None,
                tornado: Optional[str] = None, progress: ProgressArg = None) -> Study:
    """Exact derivatives of one revolution's signals and figures of merit
    with respect to the parameter paths ``wrt`` (default: every continuous
    path that changes the revolution), as ``expander sensitivity``: tables
    ``sensitivity_pistons``, ``sensitivity_machine``, ``sensitivity_joints``
    (``d_<column>_d_<path>`` and the normalised ``rel_<column>_rel_<path>``,
    NaN where the CSV's field is empty), ``summary`` the figures' table
    (``sensitivity_figures.json``: parameters, figures with their
    derivatives). ``tornado`` names a figure, checked as the command checks
    it."""
    rpm_f, fill_f, no_steam_b = _case(rpm, fill, no_steam, steps)
    text, sets = _params(params, set)
    if wrt is not None:
        if isinstance(wrt, str):
            wrt = [w.strip() for w in wrt.split(",")]
        wrt = [str(w) if isinstance(w, str) else _type_error("wrt", w) for w in wrt]
    with progress_for("expander sensitivities", progress) as p:
        tables, figures = _native.expander_sensitivity(text, sets, rpm_f, fill_f, no_steam_b, steps, wrt,
                                                       tornado, p)
    summary = json.loads(figures)
    return Study({f[:-4]: Table(f[:-4], "sensitivity", c, v, {}) for (f, c, v) in tables}, summary)


def _type_error(what: str, x: Any) -> str:
    raise TypeError("%s: a parameter path must be a string, got %s" % (what, type(x).__name__))


def tribology(rpm: Optional[float] = None, fill: Optional[float] = None, params: Params = None,
              set: Optional[Mapping[str, float]] = None, steps: Optional[int] = None,
              no_steam: Optional[bool] = None, progress: ProgressArg = None) -> Study:
    """The contact interfaces' load cycles over one revolution, as
    ``expander tribology``: one table per interface (``{interface}.csv``:
    time, angle, normal load, sliding speed, pressure, PV, friction power
    and the kind's own columns), ``summary`` its ``summary.json``."""
    rpm_f, fill_f, no_steam_b = _case(rpm, fill, no_steam, steps)
    text, sets = _params(params, set)
    with progress_for("expander tribology", progress) as p:
        tables, summary = _native.expander_tribology(text, sets, rpm_f, fill_f, no_steam_b, steps, p)
    return Study({f[:-4]: Table(f[:-4], "tribology", c, v, {}) for (f, c, v) in tables}, json.loads(summary))


def free(fill: Optional[float] = None, params: Params = None, set: Optional[Mapping[str, float]] = None,
         start_rpm: Optional[float] = None, revolutions: Optional[int] = None,
         progress: ProgressArg = None) -> Table:
    """The free-running machine (shaft speed from the steam, the brake and
    the flywheel), as ``expander free``: its ``free_fill{fill}.csv`` table
    (``time_s``, ``phi_deg``, ``speed_rpm``, ``brake_torque_nm``), the
    per-revolution mean speed and ripple in ``facts`` (its JSON)."""
    if revolutions is not None and (isinstance(revolutions, bool) or not isinstance(revolutions, numbers.Integral)):
        raise TypeError("revolutions must be an integer, got %s" % type(revolutions).__name__)
    text, sets = _params(params, set)
    with progress_for("expander free (degrees)", progress) as p:
        name, columns, values, summary = _native.expander_free(
            text, sets, _opt_number("fill", fill), _opt_number("start_rpm", start_rpm), revolutions, p)
    return Table(name, "free", columns, values, json.loads(summary))


class Optimum:
    """The result of :func:`optimize`: ``params`` the optimised parameter
    file's text (``optimum.toml``), ``history`` a :class:`Table` as
    ``optimize_history.csv`` (``pass``, ``iteration``, ``objective``,
    ``violation``, the varied paths), ``report`` the content of
    ``optimize.json`` but its program and run time."""

    def __init__(self, params: str, history: Table, report: Dict[str, Any]) -> None:
        self.params = params
        self.history = history
        self.report = report

    @property
    def x(self) -> Dict[str, float]:
        """The varied paths at the optimum."""
        return {v["path"]: v["optimum"] for v in self.report["variables"]}

    @property
    def feasible(self) -> bool:
        """Whether every limit is met."""
        return bool(self.report["feasible"])

    def __repr__(self) -> str:
        o = self.report["objective"]
        return "<Optimum: objective %r -> %r, %d iterations>" % (o["start"], o["optimum"], self.report["iterations"])


def _term(spec: Any) -> Tuple[str, float, bool]:
    if isinstance(spec, str):
        return spec, 1.0, False
    if isinstance(spec, tuple) and len(spec) == 2 and isinstance(spec[0], str):
        return spec[0], float(_opt_number("weight of `%s`" % spec[0], spec[1])), False
    raise TypeError("an objective term is a figure's name or (figure, weight), got %r" % (spec,))


def optimize(minimize: Union[str, Sequence[Any]], vary: Mapping[str, Tuple[float, float]], rpm: Optional[float] = None,
             fill: Optional[float] = None, params: Params = None, set: Optional[Mapping[str, float]] = None,
             steps: Optional[int] = None, no_steam: Optional[bool] = None,
             subject_to: Sequence[str] = (), counterweights: int = 0, max_iterations: int = 100,
             gradient: str = "exact", progress: ProgressArg = None) -> Optimum:
    """Minimises figures of merit over parameter paths, as ``expander
    optimize``: ``minimize`` a figure (``NAME^2`` for its square) or a list
    of figures and ``(figure, weight)`` terms (the first of weight 1 as
    ``--minimize``, the rest as ``--weight``); ``vary`` maps a path to its
    bounds ``(lower, upper)``; ``subject_to`` limits as ``"FIGURE<=VALUE"``
    or ``"FIGURE>=VALUE"``; ``counterweights`` point counterweights of zero
    mass added first (``bodies.counterweights[k].*``, as
    ``--counterweights``). ``gradient``: ``"exact"`` or ``"differences"``.
    A run that ends without a valid optimum or with unmet limits returns
    its :class:`Optimum` (``feasible``, ``report["failure"]``) as the
    command writes its files before it fails."""
    terms = [_term(minimize)] if isinstance(minimize, str) else [_term(t) for t in minimize]
    if not terms:
        raise ParameterError("minimize: at least one figure of merit")
    if not isinstance(vary, Mapping) or not vary:
        raise TypeError("vary must be a non-empty dict of parameter paths to (lower, upper)")
    variables = []
    for path, bounds in vary.items():
        if not isinstance(path, str) or not isinstance(bounds, (tuple, list)) or len(bounds) != 2:
            raise TypeError("vary: `%s` must map to (lower, upper)" % (path,))
        variables.append((path, float(_opt_number(path, bounds[0])), float(_opt_number(path, bounds[1]))))
    limits = []
    for text_limit in subject_to:
        if not isinstance(text_limit, str):
            raise TypeError("subject_to: a limit is text like 'total_mass_kg<=8', got %r" % (text_limit,))
        for rel in ("<=", ">="):
            if rel in text_limit:
                figure, value = text_limit.split(rel, 1)
                try:
                    v = float(value)
                except ValueError:
                    raise ParameterError("limit on `%s`: `%s` is not a number" % (figure.strip(), value.strip())) from None
                limits.append((figure.strip(), rel, v))
                break
        else:
            raise ParameterError("subject_to `%s`: expected FIGURE<=VALUE or FIGURE>=VALUE" % text_limit)
    for what, n in (("counterweights", counterweights), ("max_iterations", max_iterations)):
        if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 0:
            raise TypeError("%s must be a non-negative integer, got %r" % (what, n))
    rpm_f, fill_f, no_steam_b = _case(rpm, fill, no_steam, steps)
    text, sets = _params(params, set)
    with progress_for("expander optimize (iterations)", progress) as p:
        toml, history, report = _native.expander_optimize(
            [(f, w, sq) for (f, w, sq) in terms], variables, text, sets, rpm_f, fill_f, no_steam_b, steps, limits,
            int(counterweights), int(max_iterations), gradient, p)
    names = ["pass", "iteration", "objective", "violation"] + [v[0] for v in variables]
    rows = np.array([[float(a), float(b), c, d] + list(x) for (a, b, c, d, x) in history], dtype=np.float64)
    return Optimum(toml, Table("optimize_history", "optimize", names, rows.reshape(len(history), len(names)), {}),
                   json.loads(report))
