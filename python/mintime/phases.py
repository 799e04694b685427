"""Phases written in Python: a sequence of phases, each with its own dynamics, bounds and free
duration, joined by linkage constraints, made into one mintime.Problem by the construction of the
C++ make_multiphase_problem (docs/solvers.md, "Phases"): phase i time-scaled onto s ∈ [0, 1],

    dx_i/ds = d_i f_i(x_i, u_i, p_i, t_i),   t_i = d_1 + … + d_{i−1} + s d_i,

the phases side by side (states and controls stacked), the durations d_i static parameters
bounded by each phase's [final_time_min, final_time_max] and started at its final_time_guess, the
combined tf fixed at 1, the objective Σ_i (w_t,i d_i + w_L,i d_i ∫₀¹ L_i ds + Φ_i), and the linkage
ℓ(x(0), x(1), d) over every phase's stacked initial and final states and the durations, bounded
by linkage_lower and linkage_upper, before each phase's own endpoint constraints ψ_i.

    motor = mintime.Phase(lambda x, u: [x[1], u[0]], initial_state=[0, 0], control_lower=[-1], control_upper=[1])
    brake = mintime.Phase(lambda x, b: [x[1], -b[0]], final_state=[0.75, 0], control_lower=[0], control_upper=[2])
    cart = mintime.Phases([motor, brake], linkage=lambda x0, xf, d: [x0[2] - xf[0], x0[3] - xf[1]])
    result = mintime.solve(cart.problem)
    first, second = cart.trajectories(result)
"""

import math as _math

import numpy as _np

from .problem import Problem, _arguments_taken, _invalid


class Phase:
    """One phase: a Problem's keywords (docs/python.md, "Your own problem"), its duration bounded
    by final_time_min and final_time_max and started at final_time_guess; initial_state and
    final_state default to free (the linkage joins the phases)."""

    def __init__(self, dynamics, initial_state=None, final_state=None, *, control_lower=None, control_upper=None,
                 state_lower=None, state_upper=None, running_cost=None, mayer_cost=None, path=None, path_lower=None,
                 path_upper=None, endpoint=None, endpoint_lower=None, endpoint_upper=None, parameter_lower=None,
                 parameter_upper=None, parameter_guess=None, final_time_min=0.0, final_time_max=100.0,
                 final_time_guess=1.0, final_time_weight=1.0, running_cost_weight=1.0, state_count=None):
        self.__dict__.update(locals())
        del self.__dict__["self"]
        given = next((v for v in (initial_state, final_state, state_lower, state_upper) if v is not None), None)
        self.n = state_count if state_count is not None else (len(given) if given is not None else 0)
        if self.n == 0:
            raise _invalid("initial_state", initial_state, "or final_state, state_lower or state_count must give the "
                           "phase's number of states")
        control = control_lower if control_lower is not None else control_upper
        self.m = len(control) if hasattr(control, "__len__") else 0
        if self.m == 0:
            raise _invalid("control_lower", control_lower, "must hold one bound per control (or give control_upper)")
        parameter = parameter_lower if parameter_lower is not None else parameter_upper
        self.np = len(parameter) if hasattr(parameter, "__len__") else 0


def _stacked(phases, name, count, default):
    """The phases' per-state (or per-control) lists one after the other; `default` where a phase has none."""
    out = []
    for k, phase in enumerate(phases):
        values = getattr(phase, name)
        size = count(phase)
        if values is None:
            values = [default] * size
        if len(values) != size:
            raise _invalid(f"phases[{k}].{name}", values, f"must hold {size} values")
        out += list(values)
    return out


def _bound_middle(lower, upper):
    """Where a parameter starts without a guess, as the C++ bound_middle: the middle of finite
    bounds, else the finite side's value nearest 0 (0 itself when inside), else 0."""
    if _math.isfinite(lower) and _math.isfinite(upper):
        return 0.5 * (lower + upper)
    return min(max(0.0, lower), upper)


def _parameter_guess(phase):
    """A phase's parameters' start: its parameter_guess, or the middle of each one's bounds."""
    if phase.parameter_guess is not None:
        return [float(v) for v in phase.parameter_guess]
    lower = phase.parameter_lower or [-_math.inf] * phase.np
    upper = phase.parameter_upper or [_math.inf] * phase.np
    return [_bound_middle(lo, hi) for lo, hi in zip(lower, upper)]


def _call_taking(function, taken, arguments):
    """function called with the arguments it takes, from {name: value}."""
    return function(*[arguments[a] for a in taken])


def _untimed(timed, function):
    """`function` (s, x, u, p) as the combined problem takes it: as is when a phase takes t, else
    without s, which the combined problem then does not carry."""
    return function if timed else (lambda x, u, p: function(None, x, u, p))


def _flat(values):
    """A function's values as a flat list (one value: a list of it)."""
    if isinstance(values, (list, tuple, _np.ndarray)):
        return list(_np.asarray(values, dtype=object).ravel())
    return [values]


class Phases:
    """Phases joined into one Problem (``problem``), with each phase's share of a solution in real
    time from ``trajectories(result)``."""

    def __init__(self, phases, linkage=None, linkage_lower=None, linkage_upper=None, name="phases"):
        phases = list(phases)
        if not phases or not all(isinstance(p, Phase) for p in phases):
            raise _invalid("phases", phases, "must be a non-empty sequence of mintime.Phase")
        self.phases, self.name = phases, name
        k = len(phases)
        self._n = [p.n for p in phases]
        self._m = [p.m for p in phases]
        self._np = [p.np for p in phases]
        self._x_at = _np.cumsum([0] + self._n)
        self._u_at = _np.cumsum([0] + self._m)
        self._p_at = k + _np.cumsum([0] + self._np)  # the durations come first
        self._taken = [{f: _arguments_taken(getattr(p, f), f"phases[{i}].{f}", p.np)
                        for f in ("dynamics", "path", "running_cost") if getattr(p, f) is not None}
                       for i, p in enumerate(phases)]
        timed = any("t" in t for taken in self._taken for t in taken.values())
        self.problem = Problem(self._dynamics(timed), **self._bounds(), **self._functions(timed, linkage),
                               **self._linkage_bounds(linkage, linkage_lower, linkage_upper), name=name)

    def _slices(self, i, x, u, p):
        """Phase i's states, controls, parameters and duration in the combined arrays."""
        return (x[self._x_at[i]:self._x_at[i + 1]], u[self._u_at[i]:self._u_at[i + 1]],
                p[self._p_at[i]:self._p_at[i + 1]], p[i])

    def _phase_time(self, i, s, p):
        """t_i = d_1 + … + d_{i−1} + s d_i."""
        start = 0.0
        for j in range(i):
            start = start + p[j]
        return start + s * p[i]

    def _point(self, i, function, s, x, u, p):
        """Phase i's point function at the combined point."""
        xi, ui, pi, _ = self._slices(i, x, u, p)
        t = self._phase_time(i, s, p) if "t" in self._taken[i][function] else None
        return _flat(_call_taking(getattr(self.phases[i], function), self._taken[i][function],
                                  {"t": t, "x": xi, "u": ui, "p": pi}))

    def _dynamics(self, timed):
        def dynamics(s, x, u, p):
            out = []
            for i in range(len(self.phases)):
                out += [p[i] * v for v in self._point(i, "dynamics", s, x, u, p)]
            return out
        return _untimed(timed, dynamics)

    def _functions(self, timed, linkage):
        """The combined path constraints, running cost, Mayer cost and endpoint constraints."""
        k = len(self.phases)
        pathed = [i for i in range(k) if self.phases[i].path is not None]
        costed = [i for i in range(k) if self.phases[i].running_cost is not None]

        def path(s, x, u, p):
            return [v for i in pathed for v in self._point(i, "path", s, x, u, p)]

        def running_cost(s, x, u, p):
            total = 0.0
            for i in costed:
                total = total + self.phases[i].running_cost_weight * p[i] * self._point(i, "running_cost", s, x, u,
                                                                                          p)[0]
            return total

        out = {"mayer_cost": self._mayer, "endpoint": self._endpoint(linkage)}
        if pathed:
            out["path"] = _untimed(timed, path)
        if costed:
            out["running_cost"] = _untimed(timed, running_cost)
        return out

    def _phase_endpoint(self, i, function, x0, xf, p):
        """Phase i's endpoint function of its own x(0), x(1), duration (as tf) and parameters."""
        phase = self.phases[i]
        f = getattr(phase, function)
        a, b = self._x_at[i], self._x_at[i + 1]
        xi0, xif, pi = x0[a:b], xf[a:b], p[self._p_at[i]:self._p_at[i + 1]]
        with_p = _arguments_taken(f, f"phases[{i}].{function}", phase.np, True)
        return _flat(f(xi0, xif, p[i], *([pi] if with_p else [])))

    def _mayer(self, x0, xf, tf, p):
        total = 0.0
        for i, phase in enumerate(self.phases):
            total = total + phase.final_time_weight * p[i]
            if phase.mayer_cost is not None:
                total = total + self._phase_endpoint(i, "mayer_cost", x0, xf, p)[0]
        return total

    def _endpoint(self, linkage):
        k = len(self.phases)

        def endpoint(x0, xf, tf, p):
            out = _flat(linkage(x0, xf, p[:k])) if linkage is not None else []
            for i, phase in enumerate(self.phases):
                if phase.endpoint is not None:
                    out += self._phase_endpoint(i, "endpoint", x0, xf, p)
            return out
        return endpoint

    def _output_count(self, i, function):
        """How many values phase i's `function` returns: it recorded once on symbols of its own."""
        from . import symbolic
        phase = self.phases[i]
        probe = symbolic.Recording(2 * phase.n + phase.m + phase.np + 2)
        x, xf = symbolic.symbols(probe, 0, phase.n), symbolic.symbols(probe, phase.n, phase.n)
        u = symbolic.symbols(probe, 2 * phase.n, phase.m)
        p = symbolic.symbols(probe, 2 * phase.n + phase.m, phase.np)
        t = symbolic.symbols(probe, 2 * phase.n + phase.m + phase.np, 2)
        f = getattr(phase, function)
        if function in ("path", "running_cost"):
            return len(_flat(_call_taking(f, self._taken[i][function], {"t": t[0], "x": x, "u": u, "p": p})))
        with_p = _arguments_taken(f, f"phases[{i}].{function}", phase.np, True)
        return len(_flat(f(x, xf, t[1], *([p] if with_p else []))))

    def _linkage_count(self, linkage):
        """How many linkage constraints: ℓ recorded once on symbols."""
        from . import symbolic
        n, k = sum(self._n), len(self.phases)
        probe = symbolic.Recording(2 * n + k)
        return len(_flat(linkage(symbolic.symbols(probe, 0, n), symbolic.symbols(probe, n, n),
                                 symbolic.symbols(probe, 2 * n, k))))

    def _constraint_bounds(self, function, lower_name, upper_name, default):
        """Every phase's bounds of its `function`'s values, stacked: its own, or `default` where it gives none."""
        lo, hi = [], []
        for i, phase in enumerate(self.phases):
            if getattr(phase, function) is None:
                continue
            count = self._output_count(i, function)
            lo += list(getattr(phase, lower_name)) if getattr(phase, lower_name) is not None else [default[0]] * count
            hi += list(getattr(phase, upper_name)) if getattr(phase, upper_name) is not None else [default[1]] * count
        return lo, hi

    def _linkage_bounds(self, linkage, lower, upper):
        """The endpoint bounds: the linkage's (default ℓ = 0), then each phase's ψ_i's (default ψ = 0)."""
        if linkage is None and (lower is not None or upper is not None):
            raise _invalid("linkage_lower", lower, "needs linkage, the constraints")
        count = self._linkage_count(linkage) if linkage is not None else 0
        lo = [float(v) for v in lower] if lower is not None else [0.0] * count
        hi = [float(v) for v in upper] if upper is not None else [0.0] * count
        if len(lo) != count or len(hi) != count:
            raise _invalid("linkage_lower", lower, f"must hold {count} values, one per linkage constraint")
        phase_lo, phase_hi = self._constraint_bounds("endpoint", "endpoint_lower", "endpoint_upper", (0.0, 0.0))
        return {"endpoint_lower": lo + phase_lo, "endpoint_upper": hi + phase_hi}

    def _bounds(self):
        """The combined bounds: stacked states, controls and conditions; durations then parameters."""
        phases = self.phases
        free = (-_math.inf, _math.inf)
        path_lower, path_upper = self._constraint_bounds("path", "path_lower", "path_upper", free)

        def conditions(name):
            out = []
            for phase in phases:
                values = getattr(phase, name)
                out += [free] * phase.n if values is None else list(values)
            return out
        return dict(
            initial_state=conditions("initial_state"), final_state=conditions("final_state"),
            state_lower=_stacked(phases, "state_lower", lambda p: p.n, -_math.inf),
            state_upper=_stacked(phases, "state_upper", lambda p: p.n, _math.inf),
            control_lower=_stacked(phases, "control_lower", lambda p: p.m, -_math.inf),
            control_upper=_stacked(phases, "control_upper", lambda p: p.m, _math.inf),
            path_lower=path_lower or None, path_upper=path_upper or None,
            parameter_lower=[p.final_time_min for p in phases] + _stacked(phases, "parameter_lower", lambda p: p.np,
                                                                          -_math.inf),
            parameter_upper=[p.final_time_max for p in phases] + _stacked(phases, "parameter_upper", lambda p: p.np,
                                                                          _math.inf),
            parameter_guess=[p.final_time_guess for p in phases] + [v for p in phases for v in _parameter_guess(p)],
            final_time_min=1.0, final_time_max=1.0, final_time_guess=1.0, final_time_weight=0.0,
            running_cost_weight=1.0)

    def trajectories(self, result):
        """Each phase's share of `result` (a solve of ``problem``) in real time: a list of
        PhaseTrajectory (start_time, duration, times, states, controls, parameters)."""
        k = len(self.phases)
        durations = [float(d) for d in result.static_parameters[:k]]
        out, start = [], 0.0
        for i in range(k):
            out.append(PhaseTrajectory(start, durations[i], start + result.times * durations[i],
                                       result.states[:, self._x_at[i]:self._x_at[i + 1]],
                                       result.controls[:, self._u_at[i]:self._u_at[i + 1]],
                                       result.static_parameters[self._p_at[i]:self._p_at[i + 1]]))
            start += durations[i]
        return out


class PhaseTrajectory:
    """One phase's share of a solution in real time: ``start_time`` and ``duration`` (s), ``times``
    (start_time + s d at every collocation point), ``states``, ``controls``, ``parameters``."""

    def __init__(self, start_time, duration, times, states, controls, parameters):
        self.start_time, self.duration = start_time, duration
        self.times, self.states, self.controls, self.parameters = times, states, controls, parameters

    def __repr__(self):
        return f"PhaseTrajectory(start_time={self.start_time!r}, duration={self.duration!r})"
