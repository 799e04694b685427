"""mintime: numerical verification of minimum-time control laws, from Python.

The functions run mintime's commands in this process, with the same options, defaults,
validation and results as the ``mintime`` command line: a keyword argument is the command's option
with its dashes as underscores (``--tf-guess`` is ``tf_guess``), and each result's ``json`` is
exactly what ``mintime COMMAND --json`` prints for the same arguments. Each function is the
library's typed request, its keywords generated from the request's option table, as the command
line's flags are. Trajectories come as NumPy arrays.

    import mintime
    result = mintime.solve("double-integrator", intervals=200)
    result.final_time, result.states[:, 0]
    report = mintime.verify(lambda t, x: -1.0 if x[0] + 0.5 * x[1] * abs(x[1]) > 0 else 1.0)
    report.verdict

Errors are exceptions: ``InvalidArgument`` (a ``ValueError``) names the parameter, ``SolverError``
carries the solver's status, ``OSError`` an output that could not be written, ``InternalError`` a
bug in mintime. The GIL is released while mintime computes; a Python law is called with it held.
docs/python.md has the details.
"""

import math as _math
import numbers as _numbers
import typing as _typing

import numpy as _np

from . import _mintime
from .phases import Phase, Phases, PhaseTrajectory
from .problem import Problem
from .symbolic import Symbol, acos, asin, atan, atan2, cos, cosh, exp, log, maximum, minimum, sin, sinh, sqrt, tan, tanh

__version__ = _mintime.version  # the command line's --version

__all__ = [
    "solve", "verify", "reproduce", "merge", "laws", "Problem", "Phase", "Phases", "PhaseTrajectory",
    "InvalidArgument", "SolverError", "InternalError",
    "SolveResult", "Refinement", "Certificate", "Condition", "Arc", "VerificationReport", "Check", "ClosedLoop",
    "SweepReport", "Reproduction", "MonteCarlo", "Symbol", "sqrt", "exp", "log", "sin", "cos", "tan", "asin", "acos",
    "atan", "atan2", "sinh", "cosh", "tanh", "minimum", "maximum",
]


class InvalidArgument(ValueError):
    """A bad argument: ``parameter`` is its name, ``value`` its value as text, ``requirement`` the rule."""

    def __init__(self, parameter, value, requirement):
        self.parameter, self.value, self.requirement = parameter, value, requirement
        super().__init__(f"{parameter} = {value}: {requirement}" if parameter else requirement)


class SolverError(RuntimeError):
    """A solve or computation that did not succeed: ``solver_status`` is Ipopt's status where there
    was a solve (else None), ``result`` the unconverged ``SolveResult`` where there is one."""

    def __init__(self, message, solver_status=None, result=None):
        self.solver_status, self.result = solver_status, result
        super().__init__(message)


class InternalError(RuntimeError):
    """A bug in mintime (the command line's exit status 70): a broken invariant or an unexpected
    exception in its C++ code. The message says what; please report it with the call that led to it."""


def _refuse_unknown(function, keywords, options):
    """InvalidArgument for the first keyword that is not among `options`."""
    for keyword, value in keywords.items():
        if keyword not in options:
            raise InvalidArgument(keyword, repr(value), f"is not a parameter of mintime.{function} "
                                  f"(help(mintime.{function}) lists them)")


class _Fields:
    """Every top-level field of the command's JSON as an attribute, and the JSON as ``json``."""

    def __init__(self, report):
        self.json = report
        for key, value in report.items():
            setattr(self, key, value)

    def __repr__(self):
        shown = {k: v for k, v in self.json.items() if not isinstance(v, (dict, list))}
        return f"{type(self).__name__}({', '.join(f'{k}={v!r}' for k, v in shown.items())})"


def _number(value):
    """A JSON number as a float; NaN for null (what a result does not have)."""
    return float("nan") if value is None else float(value)


def _switch_times(by_name):
    """Switch times by signal name, each a NumPy array: the one shape of every result's switch times."""
    return {name: _np.asarray(times, dtype=float) for name, times in (by_name or {}).items()}


class Condition:
    """One of Pontryagin's conditions checked on a refined optimum: ``name``, ``passed``,
    ``value``, ``tolerance`` and ``tolerance_source`` (where the tolerance comes from), ``detail``."""

    def __init__(self, condition):
        self.json = condition
        self.name, self.passed, self.detail = condition["name"], condition["passed"], condition.get("detail", "")
        self.value, self.tolerance = _number(condition.get("value")), _number(condition.get("tolerance"))
        self.tolerance_source = condition.get("tolerance_source", "")

    def __repr__(self):
        return f"Condition({self.name!r}, passed={self.passed}, value={self.value!r}, tolerance={self.tolerance!r})"


class Certificate:
    """Pontryagin's conditions on the refined arcs: ``passed`` (all of them), ``conditions``
    (each a Condition) and ``missing_switches`` (switches the switching functions call for that the
    arcs do not have)."""

    def __init__(self, certificate):
        self.json = certificate
        self.passed = certificate["passed"]
        self.conditions = [Condition(c) for c in certificate["conditions"]]
        self.missing_switches = list(certificate.get("missing_switches", []))

    def __repr__(self):
        return f"Certificate(passed={self.passed}, {len(self.conditions)} conditions)"


class Arc:
    """One arc of a refined bang-bang optimum: ``start`` and ``duration`` (s) and ``control``, the
    value of each control on it by name."""

    def __init__(self, arc):
        self.start, self.duration, self.control = float(arc["start"]), float(arc["duration"]), dict(arc["control"])

    def __repr__(self):
        return f"Arc(start={self.start!r}, duration={self.duration!r}, control={self.control!r})"


class Refinement:
    """The switching-time refinement of a bang-bang optimum (``solve(..., refine=True)``):
    ``status`` ("refined", "failed" or "not_applicable") and ``reason``; ``final_time`` (NaN
    unless refined) beside ``collocation_final_time``; ``switch_times`` (by control, NumPy arrays);
    ``arcs`` (each an Arc); ``certificate`` (a Certificate, None unless refined); the errors
    ``final_time_error``, ``integrator_error``, ``terminal_defect``; ``iterations``, ``solves``,
    ``seconds``; the whole JSON as ``json``."""

    def __init__(self, refinement):
        self.json = refinement
        self.status, self.reason = refinement["status"], refinement.get("reason", "")
        for name in ("final_time", "collocation_final_time", "final_time_change", "final_time_error",
                     "integrator_error", "terminal_defect", "seconds"):
            setattr(self, name, _number(refinement.get(name)))
        self.iterations, self.solves = refinement.get("iterations", 0), refinement.get("solves", 0)
        self.switch_times = _switch_times(refinement.get("switch_times"))
        self.arcs = [Arc(a) for a in refinement.get("arcs") or []]
        certificate = refinement.get("certificate")
        self.certificate = Certificate(certificate) if certificate else None
        self.terminal_multipliers = dict(refinement.get("terminal_multipliers") or {})

    def __repr__(self):
        return f"Refinement({self.status!r}, final_time={self.final_time!r}, {len(self.arcs)} arcs)"


class ClosedLoop:
    """The law's closed-loop run from the initial state, a row per sample period: ``times``,
    ``states`` and ``controls`` (the control held from each sample; NaN in the last row, where the
    run arrived or ended)."""

    def __init__(self, arrays):
        self.times = arrays["times"]
        self.states = arrays["states"]
        self.controls = arrays["controls"]

    def __repr__(self):
        return f"ClosedLoop({len(self.times)} samples)"


class SolveResult(_Fields):
    """What ``mintime solve --json`` prints, as attributes (``status``, ``solver_status``,
    ``final_time`` and ``objective`` (NaN unless converged), ``iterations``, ``solve_seconds``,
    ``max_violation``, ``switch_times`` (by signal, NumPy arrays), ``attempts``, ``parameters``,
    ``refinement`` (a Refinement, None without refine=True), ...) and as the dict ``json``; and the kept
    solution as NumPy arrays: ``times`` (every collocation point), ``states``, ``controls`` and
    ``path_values`` (a row per point), ``is_node`` (False at Hermite–Simpson midpoints),
    ``costate_times`` and ``costates`` (a row per interval), ``static_parameters``."""

    def __init__(self, report, arrays):
        super().__init__(report)
        # What a solve that did not converge does not have: NaN, not a number that looks like one.
        for name in ("final_time", "objective"):
            if getattr(self, name, None) is None:
                setattr(self, name, float("nan"))
        self.switch_times = _switch_times(report.get("switch_times"))
        self.refinement = Refinement(report["refinement"]) if report.get("refinement") else None
        empty = _np.zeros((0, 0))
        self.times = arrays.get("times", _np.zeros(0))
        self.states = arrays.get("states", empty)
        self.controls = arrays.get("controls", empty)
        self.path_values = arrays.get("path_values", empty)
        self.is_node = arrays.get("is_node", _np.zeros(0, dtype=bool))
        self.costate_times = arrays.get("costate_times", _np.zeros(0))
        self.costates = arrays.get("costates", empty)
        self.static_parameters = arrays.get("parameters", _np.zeros(0))


class Check:
    """One optimality condition's verdict: ``name``, ``status`` ("pass", "fail", "unverified"),
    ``value``, ``tolerance``, ``joint`` (the paper's case: 1 or 2, None for a shared check), and
    the check's whole JSON as ``json``."""

    def __init__(self, check, joint=None):
        self.json = check
        self.name, self.status = check["name"], check["status"]
        self.value, self.tolerance = check.get("value"), check.get("tolerance")
        self.joint = joint

    def __repr__(self):
        where = f", joint={self.joint}" if self.joint is not None else ""
        return f"Check({self.name!r}, {self.status!r}, value={self.value!r}, tolerance={self.tolerance!r}{where})"


class VerificationReport(_Fields):
    """What ``mintime verify --json`` prints, as attributes and as ``json``; ``verdict`` ("pass",
    "fail" or "unverified"), ``checks`` (every Check, in the report's order), ``failed`` (the
    names of the failed checks, sorted); and for a problem other than the paper's, the law's run
    from its initial state as ``closed_loop`` (a ClosedLoop; None for the paper's case, whose runs
    are the arm's: mintime.reproduce)."""

    def __init__(self, report, closed_loop=None):
        super().__init__(report)
        self.checks = [Check(c, c.get("joint")) for c in report["checks"]]
        self.failed = sorted({c.name for c in self.checks if c.status == "fail"})
        self.closed_loop = ClosedLoop(closed_loop) if closed_loop is not None else None


class SweepReport(_Fields):
    """What ``mintime verify --sweep --json`` prints: ``verdict``, ``csv`` (the path of the
    sweep's table, one row per state), ``states``, ``passed``, ``failed``, ``unverified``,
    ``failed_checks``, ...; ``table()`` reads the CSV as a NumPy structured array."""

    def table(self):
        """The sweep's CSV (its first line holds the parameters) as a NumPy structured array."""
        return _np.genfromtxt(self.csv, delimiter=",", names=True, dtype=None, encoding="utf-8", skip_header=1)


class Reproduction(_Fields):
    """What ``mintime reproduce --json`` prints (``joints``: per joint the switch and arrival
    times beside the closed form's and the paper's; ``parameters``), and the run as NumPy
    arrays, a row per sample: ``t``, ``theta``, ``theta_dot``, ``v``, ``tau``, ``measured_theta``,
    ``estimated_theta``, ``estimated_theta_dot`` (two columns each: the joints); ``switch_times``,
    each joint's by its control ("v1", "v2"), NumPy arrays."""

    def __init__(self, report, arrays):
        super().__init__(report)
        for key, value in arrays.items():
            setattr(self, key, value)
        # Each joint's v switches, by the joint's control: the shape of every result's switch times.
        self.switch_times = _switch_times({f"v{j['joint']}": j["switch_times"] for j in report["joints"]})


class MonteCarlo(_Fields):
    """What ``mintime reproduce --runs N --json`` prints: per law and joint the statistics."""


# The options of mintime.verify, from the library's table: {name: (kind, default, doc, choices)};
# `law` is the function's first parameter, and a law library (with its limits) is the command line's.
_VERIFY_OPTIONS = {name: (kind, default, doc, choices)
                   for name, kind, default, doc, choices in _mintime.verify_options()
                   if name not in ("law", "law_library", "law_timeout", "law_in_process")}


# The options of mintime.solve, from the library's table: {name: (kind, default, doc, choices)}.
_SOLVE_OPTIONS = {name: (kind, default, doc, choices)
                  for name, kind, default, doc, choices in _mintime.solve_options()}


def solve(problem="double-integrator", **options):
    """Solves an optimal-control problem by direct collocation with Ipopt (``mintime solve``).

    ``problem`` is a mintime.Problem of your own, or a built-in one: "double-integrator",
    "arm-acceleration", "arm-torque", "dubins-car". Every other keyword is an option of the solve
    (below), None meaning its default, and ``csv`` a file to write the solution and costates to
    (only when the solve converged). A Problem holds its own model and bounds (the built-in
    problems' options and tf_max do not apply) and starts from its final_time_guess unless
    tf_guess lists guesses.
    Returns a SolveResult; raises InvalidArgument naming a bad parameter, and SolverError (with
    ``solver_status`` and the unconverged ``result``) when the solver does not converge or the
    refinement asked for by ``refine=True`` fails. A refined trajectory that fails Pontryagin's
    conditions is a result (``result.refinement``), not an error.
    """
    own = problem if isinstance(problem, Problem) else None
    keywords = dict(options) if own else dict(problem=problem, **options)
    csv, progress = keywords.pop("csv", None), keywords.pop("progress", None)
    _refuse_unknown("solve", keywords, _SOLVE_OPTIONS)
    if csv is not None and (not isinstance(csv, str) or not csv):
        raise InvalidArgument("csv", repr(csv), "must be the path of a file to write")
    run = _library_call(_mintime.solve, keywords, csv or "", own._core if own else None, progress=progress)
    result = SolveResult(run["json"], run["solution"])
    status = result.json.get("solver_status")
    if not run["converged"]:
        past = ": past max_seconds" if status == "Maximum_WallTime_Exceeded" else ""
        raise SolverError(f"the solver did not converge ({status}{past}); the result is unverified"
                          + (" and no CSV was written" if csv else ""), status, result)
    refinement = result.json.get("refinement")
    if refinement is not None and refinement["status"] != "refined":
        what = "failed" if refinement["status"] == "failed" else "does not apply"
        raise SolverError(f"the refinement {what}: {refinement['reason']}; the collocation result stands "
                          "unrefined", status, result)
    return result


def _law_name(law):
    """A Python law's name in reports: "python:" and its qualified name (its class's for an instance)."""
    return "python:" + getattr(law, "__qualname__", type(law).__qualname__)


def verify(law="switching-curve", problem="paper", time_to_go=None, **options):
    """Verifies a feedback law against the numerical optimum, a verdict per optimality condition
    (``mintime verify``).

    ``law`` is the law under test:
      - a built-in law's name ("switching-curve", the paper's; "scaled-curve", "sign-error",
        "saturated-pd", wrong ones that must fail), fitted to the problem's bounds;
      - a built-in law object from ``mintime.laws``;
      - a Python callable ``u = law(t, x)``, x a NumPy array of the problem's n states, u a number
        or a sequence of its m controls; with a ``reset()`` method, it is called before every
        closed-loop run. A class instead of an instance: a fresh instance per run and joint.
    ``problem``: a mintime.Problem of your own (minimum time, its initial state fixed: the general
    verifier, its coverage box derived from the optimum unless sample_lower and sample_upper are
    given), or "paper" (each joint of the paper's arm a double integrator with x = (e, de/dt),
    n = 2, m = 1), "double-integrator" (the general verifier, n = 2, m = 1) or "arm-torque" (the
    general verifier on the arm with torque bounds, x = (θ1, θ2, θ̇1, θ̇2), n = 4, m = 2).
    ``time_to_go``: the time-to-go V the law claims, ``time_to_go(x)`` returning (V, ∇V) or None
    where V is undefined, for the general verifier's HJB checks.
    Every other keyword is an option of the verification (below), None meaning its default. Returns a VerificationReport
    (``sweep=True``: a SweepReport); its ``verdict`` is "fail" or "unverified" rather than an
    exception. Raises InvalidArgument naming a bad parameter (a law that fails at the first
    state it is given does not fit: ``law``).
    """
    own = problem if isinstance(problem, Problem) else None
    keywords = dict(options) if own else dict(problem=problem, **options)
    progress = keywords.pop("progress", None)
    _refuse_unknown("verify", keywords, _VERIFY_OPTIONS)
    python_law, name = None, "python"
    if isinstance(law, str):
        keywords["law"] = law
    elif isinstance(law, _mintime.JointLaw):
        python_law = law
    elif callable(law):
        # Its n and m are the problem's, which the request knows.
        python_law, name = law, _law_name(law)
    else:
        raise InvalidArgument("law", repr(law), "must be a built-in law's name, a mintime.laws object or a callable")
    if time_to_go is not None:
        if not callable(time_to_go):
            raise InvalidArgument("time_to_go", repr(time_to_go), "must be callable")
        if python_law is None or isinstance(law, _mintime.JointLaw):
            raise InvalidArgument("time_to_go", repr(time_to_go), "goes with a Python law, not a built-in one")
    run = _library_call(_mintime.verify, keywords, python_law, name, time_to_go, own._core if own else None,
                        progress=progress)
    report = run["json"]
    return SweepReport(report) if keywords.get("sweep") else VerificationReport(report, run.get("closed_loop"))


# The options of mintime.reproduce, from the library's table: {name: (kind, default, doc, choices)}.
_REPRODUCE_OPTIONS = {name: (kind, default, doc, choices)
                      for name, kind, default, doc, choices in _mintime.reproduce_options()}


def _request_error(error, keywords):
    """The C++ InvalidInput (option, value, requirement) as InvalidArgument; for an option that
    does not apply ("given"), the keyword's value is clearer."""
    parameter, value, requirement = error.args
    if value == "given" and parameter in keywords:
        value = repr(keywords[parameter])
    return InvalidArgument(parameter, value, requirement)


class _TextBar:
    """A progress bar on stderr: ``[#####.....] 32/64`` redrawn in place, or the iteration count
    where the total is unknown (a solve's); ended with a newline by ``close``."""

    def __init__(self, stream):
        self.stream, self.shown = stream, False

    def __call__(self, done, total):
        if total > 0:
            filled = int(30 * done / total)
            text = f"[{'#' * filled}{'.' * (30 - filled)}] {done}/{total}"
        else:
            text = f"iteration {done}"
        self.stream.write("\r" + text.ljust(48))
        self.stream.flush()
        self.shown = True

    def close(self):
        if self.shown:
            self.stream.write("\n")
            self.stream.flush()


def _progress_of(progress):
    """The progress argument as what the library calls: a callable, None (nothing), or for None
    a text bar when stderr is a terminal."""
    import sys
    if progress is False:
        return None
    if progress is None:
        stream = sys.stderr
        return _TextBar(stream) if stream is not None and stream.isatty() else None
    if not callable(progress):
        raise InvalidArgument("progress", repr(progress), "must be a callable progress(done, total), None or False")
    return progress


def _library_call(function, keywords, *outputs, progress=None):
    """function(keywords, *outputs), a typed request of the library, with its errors as this
    package's exceptions, naming the keywords given; `progress` as _progress_of takes it."""
    reporter = _progress_of(progress)
    try:
        return function(keywords, *outputs, progress=reporter)
    except _mintime.InvalidInput as error:
        raise _request_error(error, keywords) from None
    except _mintime.OutputError as error:
        raise OSError(str(error)) from None
    except _mintime.ComputationError as error:
        raise SolverError(str(error)) from None
    except _mintime.InternalError as error:
        raise InternalError(f"{error} (a bug in mintime {__version__}; please report it)") from None
    finally:
        if isinstance(reporter, _TextBar):
            reporter.close()


def _output_path(keyword, value):
    """A file or directory to write, or None; InvalidArgument for anything else."""
    if value is not None and (not isinstance(value, str) or not value or "\0" in value):
        raise InvalidArgument(keyword, repr(value), "must be the path of a file or directory to write")
    return value or ""


def reproduce(**options):
    """Simulates the paper's case on the full nonlinear arm (``mintime reproduce``): feedback
    linearization, a joint law per joint, optionally noisy measurements and observers.

    ``law`` is a built-in law's name, a ``mintime.laws`` object, or a Python callable
    ``v = law(t, x)`` with x = (e, de/dt) of one joint (an instance per joint for a class; one run,
    not a Monte Carlo study). Every keyword is an option (below), None meaning its default:
    ``noise=True`` for the paper's uniform ±0.03 rad noise and an observer, ``runs=N`` for a Monte
    Carlo study, ``plot=DIR`` for the paper's figures, ``csv=FILE`` for the trajectory. Returns a
    Reproduction (``runs``: a MonteCarlo); raises InvalidArgument naming a bad parameter.
    """
    keywords = dict(options)
    csv, plot = _output_path("csv", keywords.pop("csv", None)), _output_path("plot", keywords.pop("plot", None))
    progress = keywords.pop("progress", None)
    python_law, name = None, "python"
    law = keywords.get("law")
    if isinstance(law, _mintime.JointLaw) or (callable(law) and not isinstance(law, str)):
        python_law = keywords.pop("law")
        name = law.name if isinstance(law, _mintime.JointLaw) else _law_name(law)
    _refuse_unknown("reproduce", keywords, _REPRODUCE_OPTIONS)
    if plot and keywords.get("runs") is not None:
        raise InvalidArgument("plot", repr(plot), "excludes runs: the figures are of one run")
    run = _library_call(_mintime.reproduce, keywords, csv, plot, python_law, name, progress=progress)
    return MonteCarlo(run["json"]) if "trajectory" not in run else Reproduction(run["json"], run["trajectory"])


# The options of mintime.merge, from the library's table: {name: (kind, default, doc, choices)}.
_MERGE_OPTIONS = {name: (kind, default, doc, choices)
                  for name, kind, default, doc, choices in _mintime.merge_options()}


def merge(inputs, **options):
    """Joins the sweep.csv files of one sweep's shards (``mintime merge``): ``inputs`` the files,
    in any order (``verify(..., sweep=True, shard="K/N")`` wrote them), every other keyword an
    option (below), None meaning its default. Writes ``output``/sweep.csv and its heat maps and
    returns a SweepReport; raises InvalidArgument (parameter ``inputs``) for a file that cannot
    be read or shards that are not one sweep's, naming what differs.
    """
    if isinstance(inputs, (str, bytes)) or not all(isinstance(path, str) for path in inputs):
        raise InvalidArgument("inputs", repr(inputs), "must be a sequence of the shards' file paths")
    options = dict(options)
    progress = options.pop("progress", None)
    _refuse_unknown("merge", options, _MERGE_OPTIONS)
    run = _library_call(_mintime.merge, options, list(inputs), progress=progress)
    return SweepReport(run["json"])


_REQUIRED = object()  # a parameter of _signature's `first` without a default


def _angle(text):
    """An angle option's default text ("pi", "-5pi/6", "0") as radians."""
    if "pi" not in text:
        return float(text)
    coefficient, _, divisor = text.partition("pi")
    factor = {"": 1.0, "-": -1.0}.get(coefficient)
    factor = float(coefficient) if factor is None else factor
    return factor * _math.pi / (float(divisor.lstrip("/")) if divisor else 1.0)


def _default(kind, text):
    """An option's default as the Python value it stands for; None where the request decides
    (an empty default: e.g. tf_guess's, which depends on the problem)."""
    if kind == "flag":
        return False
    if text == "":
        return None
    return {"integer": int, "number": float, "angle": _angle,
            "numbers": lambda t: [float(v) for v in t.split(",")]}.get(kind, str)(text)


def _annotation(kind, choices):
    """The type an option's keyword takes: a Literal of its choices, or its kind's type."""
    if choices:
        return _typing.Literal[tuple(choices)]
    return {"integer": int, "number": float, "angle": _typing.Union[float, str], "flag": bool,
            "numbers": _typing.Sequence[float]}.get(kind, str)


def _signature(options, first=(), outputs=()):
    """A function's real signature: `first` (name, default or _REQUIRED, annotation) positional,
    then every option as a keyword with its default and type, then the outputs (csv, plot) as
    keywords defaulting to None. A keyword left out, or given as None, is the request's own default."""
    import inspect
    empty = inspect.Parameter.empty
    parameters = [inspect.Parameter(name, inspect.Parameter.POSITIONAL_OR_KEYWORD,
                                    default=empty if default is _REQUIRED else default, annotation=annotation)
                  for name, default, annotation in first]
    names = {name for name, _, _ in first}
    parameters += [inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=_default(kind, default),
                                     annotation=_annotation(kind, choices))
                   for name, (kind, default, _, choices) in options.items() if name not in names]
    parameters += [inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=None, annotation=str)
                   for name in outputs]
    progress = _typing.Union[_typing.Callable[[int, int], _typing.Any], bool, None]
    parameters.append(inspect.Parameter("progress", inspect.Parameter.KEYWORD_ONLY, default=None, annotation=progress))
    return inspect.Signature(parameters)


def _table_doc(command, options, outputs):
    """The options of a command as its docstring lists them."""
    lines = [f"\n    Options of mintime.{command} (keyword, default: description):"]
    lines += [f"      {name} ({default or 'None'}): {doc}" + (f" [{', '.join(choices)}]" if choices else "")
              for name, (_, default, doc, choices) in options.items()]
    lines += [f"      {name} (None): {doc}" for name, doc in outputs]
    lines += ["      progress (None): progress(done, total) called as the work goes (states, runs; a solve's "
              "iteration with total 0); None: a text bar on stderr when it is a terminal; False: nothing. "
              "Ctrl-C stops the call (KeyboardInterrupt), writing nothing"]
    return "\n".join(lines) + "\n"


class laws:
    """mintime's built-in joint laws v = law(t, (e, de/dt)) as objects, for given bounds on v:
    pass one to ``verify(law=...)`` or call it."""

    @staticmethod
    def switching_curve(v_min=-1.0, v_max=1.0):
        """The paper's law (22): bang-bang on the switching curve, the minimum-time law."""
        return _law("switching-curve", v_min, v_max)

    @staticmethod
    def scaled_curve(v_min=-1.0, v_max=1.0):
        """A wrong law: -sgn(e + 1.3 de/dt|de/dt|/(2U)), switching early; must fail."""
        return _law("scaled-curve", v_min, v_max)

    @staticmethod
    def sign_error(v_min=-1.0, v_max=1.0):
        """A wrong law: +sgn of the switching function, which drives the state away; must fail."""
        return _law("sign-error", v_min, v_max)

    @staticmethod
    def saturated_pd(v_min=-1.0, v_max=1.0):
        """A wrong law: sat(-e - 2 de/dt), stable but not time-optimal; must fail."""
        return _law("saturated-pd", v_min, v_max)


def _law(name, v_min, v_max):
    """The built-in joint law of that name for v_min <= v <= v_max; InvalidArgument naming a bad bound."""
    for keyword, value in (("v_min", v_min), ("v_max", v_max)):
        if isinstance(value, (bool, _np.bool_)) or not isinstance(value, _numbers.Real):
            raise InvalidArgument(keyword, repr(value), "must be a number")
    try:
        return _mintime.JointLaw(name, float(v_min), float(v_max))
    except _mintime.InvalidInput as error:
        raise _request_error(error, {}) from None


_PROBLEM = _typing.Union[Problem, str]
solve.__signature__ = _signature(_SOLVE_OPTIONS, first=[("problem", "double-integrator", _PROBLEM)], outputs=["csv"])
solve.__doc__ += _table_doc("solve", _SOLVE_OPTIONS,
                            [("csv", "write the solution and costates here (only when converged)")])
reproduce.__signature__ = _signature(_REPRODUCE_OPTIONS, outputs=["csv", "plot"])
reproduce.__signature__ = reproduce.__signature__.replace(parameters=[  # law: a name, or a callable
    p.replace(annotation=_typing.Union[p.annotation, _typing.Callable[..., _typing.Any]]) if p.name == "law" else p
    for p in reproduce.__signature__.parameters.values()])
reproduce.__doc__ += _table_doc("reproduce", _REPRODUCE_OPTIONS, [
    ("csv", "write the trajectory (true, measured and estimated state, v, tau) here"),
    ("plot", "write the paper's Figs. 2-6 (PNG and SVG, via gnuplot) and their CSV into this directory")])
verify.__signature__ = _signature(_VERIFY_OPTIONS, first=[
    ("law", "switching-curve", _typing.Union[str, _typing.Callable[..., _typing.Any]]), ("problem", "paper", _PROBLEM),
    ("time_to_go", None, _typing.Optional[_typing.Callable[..., _typing.Any]])])
verify.__doc__ += _table_doc("verify", _VERIFY_OPTIONS, [])
merge.__signature__ = _signature(_MERGE_OPTIONS, first=[("inputs", _REQUIRED, _typing.Sequence[str])])
merge.__doc__ += _table_doc("merge", _MERGE_OPTIONS, [])
