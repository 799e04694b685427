"""mintime.Problem: an optimal-control problem written in Python, recorded once into expression
graphs (symbolic.py) that mintime's C++ core solves and verifies with exact derivatives.

    minimize  final_time_weight·tf + running_cost_weight·∫ L dt + Φ(x(0), x(tf), tf, p)
    subject to  ẋ = f(x, u),  path_lower ≤ c(x, u) ≤ path_upper,  box bounds on x, u and p,
                initial and final conditions,  endpoint_lower ≤ ψ(x(0), x(tf), tf, p) ≤ endpoint_upper,
                final_time_min ≤ tf ≤ final_time_max.

The point functions (dynamics, running_cost, path) take (x, u) and may take the time t first and
the parameters p last: (x, u), (x, u, p), (t, x, u), (t, x, u, p), read from their parameters'
names (t, x, u, p) or else from how many they take. The endpoint functions (mayer_cost,
endpoint) take (x0, xf, tf) and may take p last. Each is called once, with NumPy arrays of symbols.
"""

import inspect as _inspect
import math as _math
import numbers as _numbers

import numpy as _np

from . import _mintime
from . import symbolic as _symbolic

_POINT_ARGUMENTS = ("t", "x", "u", "p")


def _invalid(parameter, value, requirement):
    from . import InvalidArgument  # the package's, defined in __init__
    return InvalidArgument(parameter, repr(value), requirement)


def _numbers_of(parameter, value, count=None, default=None):
    """A list of floats (None: `default` repeated, when given); InvalidArgument naming the parameter."""
    if value is None:
        if default is None:
            return None
        return [default] * (count or 0)
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise _invalid(parameter, value, "must be a sequence of numbers")
    items = list(_np.asarray(value, dtype=object).ravel())
    for v in items:
        if isinstance(v, bool) or not isinstance(v, _numbers.Real) or _math.isnan(v):
            raise _invalid(parameter, value, "must hold numbers (no NaN)")
    if count is not None and len(items) != count:
        raise _invalid(parameter, value, f"must hold {count} values, one per {_COUNT_OF[parameter]}")
    return [float(v) for v in items]


_COUNT_OF = {
    "state_lower": "state", "state_upper": "state", "control_lower": "control", "control_upper": "control",
    "path_lower": "path constraint", "path_upper": "path constraint", "endpoint_lower": "endpoint constraint",
    "endpoint_upper": "endpoint constraint", "parameter_lower": "parameter", "parameter_upper": "parameter",
    "parameter_guess": "parameter", "initial_state": "state", "final_state": "state",
}


def _condition(parameter, value, n):
    """A boundary condition per state as (lower, upper): a number fixes it, None frees it, a pair
    (lower, upper) bounds it. None for the whole list: every state free."""
    if value is None:
        return [(-_math.inf, _math.inf)] * n
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise _invalid(parameter, value,
                       "must be a sequence: a number (fixed), None (free) or (lower, upper) per state")
    items = list(value)
    if len(items) != n:
        raise _invalid(parameter, value, f"must hold {n} entries, one per state")
    out = []
    for v in items:
        if v is None:
            out.append((-_math.inf, _math.inf))
        elif isinstance(v, _numbers.Real) and not isinstance(v, bool) and _math.isfinite(v):
            out.append((float(v), float(v)))
        elif isinstance(v, (tuple, list)) and len(v) == 2:
            out.append(tuple(_numbers_of(parameter, v, 2)))
        else:
            raise _invalid(parameter, value, "holds an entry that is not a finite number, None or (lower, upper)")
    return out


def _arguments_taken(function, parameter, parameter_count, endpoint=False):
    """Which arguments a function takes, by its parameters' names, else by their count."""
    try:
        names = [q.name for q in _inspect.signature(function).parameters.values()
                 if q.kind in (q.POSITIONAL_ONLY, q.POSITIONAL_OR_KEYWORD)]
    except (TypeError, ValueError):
        raise _invalid(parameter, function, "must be a function") from None
    if endpoint:
        allowed = [3, 4] if parameter_count else [3]
        if len(names) not in allowed:
            raise _invalid(parameter, function,
                           "must take (x0, xf, tf)" + (" or (x0, xf, tf, p)" if parameter_count else ""))
        return len(names) == 4
    if set(names) <= set(_POINT_ARGUMENTS) and {"x", "u"} <= set(names):
        taken = tuple(n for n in _POINT_ARGUMENTS if n in names)
        if tuple(names) != taken:
            raise _invalid(parameter, function, "must take its arguments in the order (t, x, u, p)")
    else:
        by_count = {2: ("x", "u"), 3: ("x", "u", "p") if parameter_count else ("t", "x", "u"), 4: _POINT_ARGUMENTS}
        if len(names) not in by_count:
            raise _invalid(parameter, function, "must take (x, u), with t first and p last where it uses them")
        taken = by_count[len(names)]
    if "p" in taken and not parameter_count:
        raise _invalid(parameter, function, "takes parameters p, but the problem has none (parameter_lower)")
    return taken


def _nodes(recording, values, parameter, function):
    """The nodes of a function's outputs; InvalidArgument naming it for an output that is not a number or symbol."""
    try:
        return [recording.output(v, parameter) for v in values]
    except (TypeError, ValueError) as e:
        raise _invalid(parameter, function, str(e)) from None


def _call(function, parameter, arguments):
    """function(*arguments) recorded; its outputs as a list."""
    try:
        result = function(*arguments)
    except TypeError as e:
        if "truth value" in str(e):
            raise _invalid(parameter, function, str(e)) from None
        raise
    if isinstance(result, (list, tuple, _np.ndarray)):
        return list(_np.asarray(result, dtype=object).ravel())
    return [result]


class Problem:
    """An optimal-control problem of your own, written with Python functions: minimum time by
    default (final_time_weight 1, no running or Mayer cost). The functions are recorded once,
    here; solve it with mintime.solve(problem, ...) and verify a law on it with
    mintime.verify(law, problem=problem). Sizes: n from initial_state (or state_lower), m from
    control_lower (or control_upper), np from parameter_lower (or parameter_upper).

    initial_state and final_state hold per state a number (fixed), None (free) or (lower, upper);
    final_state None frees every state. Bounds default to none (infinite), but for final_time_max
    (100 s); endpoint constraints default to ψ = 0. state_names, control_names and path_names name
    the reports' columns (x1 …, u1 …, c1 …).

    A solve starts from states interpolated linearly from the initial to the final conditions and
    controls in the middle of their bounds, or from guess(tf) where given: (times, states,
    controls), k increasing times from 0 to tf and a row of states and of controls at each."""

    def __init__(self, dynamics, initial_state, final_state=None, *, control_lower=None, control_upper=None,
                 state_lower=None, state_upper=None, running_cost=None, mayer_cost=None, path=None,
                 path_lower=None, path_upper=None, endpoint=None, endpoint_lower=None, endpoint_upper=None,
                 parameter_lower=None, parameter_upper=None, parameter_guess=None, final_time_min=0.0,
                 final_time_max=100.0, final_time_guess=1.0, final_time_weight=1.0, running_cost_weight=1.0,
                 guess=None, name="python", state_names=None, control_names=None, path_names=None):
        n = len(initial_state) if hasattr(initial_state, "__len__") else 0
        if n == 0:
            raise _invalid("initial_state", initial_state, "must hold one entry per state")
        control = control_lower if control_lower is not None else control_upper
        m = len(control) if hasattr(control, "__len__") else 0
        if m == 0:
            raise _invalid("control_lower", control_lower, "must hold one bound per control (or give control_upper)")
        parameter = parameter_lower if parameter_lower is not None else parameter_upper
        np_ = len(parameter) if hasattr(parameter, "__len__") else 0
        self.state_count, self.control_count, self.parameter_count = n, m, np_
        self.name = name
        spec = {
            "name": str(name),
            "state_lower": _numbers_of("state_lower", state_lower, n, -_math.inf),
            "state_upper": _numbers_of("state_upper", state_upper, n, _math.inf),
            "control_lower": _numbers_of("control_lower", control_lower, m, -_math.inf),
            "control_upper": _numbers_of("control_upper", control_upper, m, _math.inf),
            "initial": _condition("initial_state", initial_state, n),
            "final": _condition("final_state", final_state, n),
            "parameter_lower": _numbers_of("parameter_lower", parameter_lower, np_, -_math.inf),
            "parameter_upper": _numbers_of("parameter_upper", parameter_upper, np_, _math.inf),
            "parameter_guess": _numbers_of("parameter_guess", parameter_guess, np_) or [],
            "state_names": list(state_names or []), "control_names": list(control_names or []),
            "path_names": list(path_names or []),
            "guess": guess,
        }
        if guess is not None and not callable(guess):
            raise _invalid("guess", guess, "must be a function guess(tf) returning (times, states, controls)")
        for key in ("final_time_min", "final_time_max", "final_time_guess", "final_time_weight",
                    "running_cost_weight"):
            value = locals()[key]
            if isinstance(value, bool) or not isinstance(value, _numbers.Real) or _math.isnan(value):
                raise _invalid(key, value, "must be a number")
            spec[key] = float(value)
        self._record_point(spec, dynamics, running_cost, path, path_lower, path_upper)
        self._record_endpoint(spec, mayer_cost, endpoint, endpoint_lower, endpoint_upper)
        try:
            self._core = _mintime.ExpressionProblem(spec)
        except _mintime.InvalidInput as error:
            parameter, value, requirement = error.args
            from . import InvalidArgument
            raise InvalidArgument(parameter, value, requirement) from None
        self.state_names = self._core.state_names
        self.control_names = self._core.control_names
        self.path_names = self._core.path_names
        self.time_dependent = spec["time_dependent"]
        self.node_count = len(spec["point"][1]) + len(spec["endpoint"][1])

    def _record_point(self, spec, dynamics, running_cost, path, path_lower, path_upper):
        """The point graph: z = (x, u, p, t), outputs f, c, L."""
        n, m, np_ = self.state_count, self.control_count, self.parameter_count
        functions = [("dynamics", dynamics)] + [(k, f) for k, f in (("path", path), ("running_cost", running_cost))
                                                if f is not None]
        if not callable(dynamics):
            raise _invalid("dynamics", dynamics, "must be a function f(x, u) returning the state's derivative")
        taken = {k: _arguments_taken(f, k, np_) for k, f in functions}
        timed = any("t" in t for t in taken.values())
        recording = _symbolic.Recording(n + m + np_ + (1 if timed else 0))
        symbols = {"x": _symbolic.symbols(recording, 0, n), "u": _symbolic.symbols(recording, n, m),
                   "p": _symbolic.symbols(recording, n + m, np_)}
        symbols["t"] = _symbolic.symbols(recording, n + m + np_, 1)[0] if timed else None
        outputs = {k: _call(f, k, [symbols[a] for a in taken[k]]) for k, f in functions}
        if len(outputs["dynamics"]) != n:
            raise _invalid("dynamics", dynamics, f"must return {n} values, one per state (it returned "
                                                 f"{len(outputs['dynamics'])})")
        nodes = _nodes(recording, outputs["dynamics"], "dynamics", dynamics)
        nc = len(outputs.get("path", []))
        if path is not None:
            nodes += _nodes(recording, outputs["path"], "path", path)
        spec["path_lower"] = _numbers_of("path_lower", path_lower, nc, -_math.inf)
        spec["path_upper"] = _numbers_of("path_upper", path_upper, nc, _math.inf)
        if path is None and (path_lower is not None or path_upper is not None):
            raise _invalid("path_lower" if path_lower is not None else "path_upper",
                           path_lower if path_lower is not None else path_upper, "needs path, the constraints")
        if running_cost is not None:
            if len(outputs["running_cost"]) != 1:
                raise _invalid("running_cost", running_cost, "must return one number")
            nodes += _nodes(recording, outputs["running_cost"], "running_cost", running_cost)
        spec.update(point=recording.graph(nodes), path_count=nc, has_running_cost=running_cost is not None,
                    time_dependent=timed)

    def _record_endpoint(self, spec, mayer_cost, endpoint, endpoint_lower, endpoint_upper):
        """The endpoint graph: e = (x(0), x(tf), p, tf), outputs ψ, Φ."""
        n, np_ = self.state_count, self.parameter_count
        recording = _symbolic.Recording(2 * n + np_ + 1)
        x0, xf = _symbolic.symbols(recording, 0, n), _symbolic.symbols(recording, n, n)
        p, tf = _symbolic.symbols(recording, 2 * n, np_), _symbolic.symbols(recording, 2 * n + np_, 1)[0]
        nodes, k = [], 0
        if endpoint is not None:
            with_p = _arguments_taken(endpoint, "endpoint", np_, True)
            values = _call(endpoint, "endpoint", [x0, xf, tf] + ([p] if with_p else []))
            k = len(values)
            nodes += _nodes(recording, values, "endpoint", endpoint)
        elif endpoint_lower is not None or endpoint_upper is not None:
            raise _invalid("endpoint_lower" if endpoint_lower is not None else "endpoint_upper",
                           endpoint_lower if endpoint_lower is not None else endpoint_upper,
                           "needs endpoint, the constraints")
        spec["endpoint_lower"] = _numbers_of("endpoint_lower", endpoint_lower, k, 0.0)
        spec["endpoint_upper"] = _numbers_of("endpoint_upper", endpoint_upper, k, 0.0)
        if mayer_cost is not None:
            values = _call(mayer_cost, "mayer_cost",
                           [x0, xf, tf] + ([p] if _arguments_taken(mayer_cost, "mayer_cost", np_, True) else []))
            if len(values) != 1:
                raise _invalid("mayer_cost", mayer_cost, "must return one number")
            nodes += _nodes(recording, values, "mayer_cost", mayer_cost)
        spec.update(endpoint=recording.graph(nodes), endpoint_count=k, has_mayer_cost=mayer_cost is not None)

    def __repr__(self):
        return (f"mintime.Problem({self.name!r}: {self.state_count} states, {self.control_count} controls, "
                f"{self.parameter_count} parameters, {self.node_count} nodes)")
