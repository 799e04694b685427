"""Symbols that record a user's function once, as an expression graph mintime's C++ core evaluates
with exact first and second derivatives (solvers/include/mintime/expression_graph.hpp).

A function of a ``mintime.Problem`` is called once with symbols in place of numbers: its ordinary
arithmetic (``+ - * / **``, unary minus, ``abs``) and the elementary functions of this module
(``mintime.sin`` ...) or NumPy's (``np.sin`` ...) on symbols add nodes to the graph. What the
function computes from numbers alone is a constant of the graph. A comparison has no value while
recording (the graph holds every state at once): ``minimum``, ``maximum`` and ``abs`` are the
branch-free forms.
"""

import math as _math
import numbers as _numbers

import numpy as _np

from . import _mintime

_OPERATIONS = _mintime.expression_operations()  # name -> the C++ ExpressionOperation's value


class Recording:
    """The graph being recorded: its nodes (operation, first, second, value) in evaluation order,
    each made once (a repeated subexpression is one node)."""

    def __init__(self, input_count):
        self.input_count = input_count
        self.nodes = []
        self._made = {}

    def node(self, operation, first=-1, second=-1, value=0.0):
        """The index of the node, made on first use."""
        key = (operation, first, second, float(value))
        index = self._made.get(key)
        if index is None:
            index = len(self.nodes)
            self.nodes.append(key)
            self._made[key] = index
        return index

    def inputs(self, first, count):
        """Inputs first … first + count − 1 as symbols."""
        return [Symbol(self, self.node("input", first + i)) for i in range(count)]

    def output(self, value, what):
        """The node of one output: a symbol of this recording or a number (a constant)."""
        try:
            node = _node_of(self, value)
        except (TypeError, ValueError) as error:
            raise type(error)(f"{what} returned {value!r}: {error}") from None
        if node is None:
            raise TypeError(f"{what} returned {value!r} ({type(value).__name__}), not a number or an expression "
                            f"of its arguments")
        return node

    def graph(self, outputs):
        """The recording as the C++ core takes it: (input_count, operations, firsts, seconds, values, outputs)."""
        operations = [_OPERATIONS[n[0]] for n in self.nodes]
        return (self.input_count, operations, [n[1] for n in self.nodes], [n[2] for n in self.nodes],
                [n[3] for n in self.nodes], list(outputs))


def _node_of(recording, value):
    """The node of an operand or an output: a symbol's, or a constant's; None for anything else."""
    if isinstance(value, Symbol):
        if value._recording is not recording:
            raise TypeError("an expression mixes symbols of two recordings")
        return value._node
    if isinstance(value, _numbers.Real) and not isinstance(value, bool):
        if not _math.isfinite(value):
            raise ValueError(f"the constant {value!r} is not a finite number")
        return recording.node("constant", value=float(value))
    return None


def _binary(operation, a, b):
    """a ⊙ b as a symbol; NotImplemented for an operand that is neither a symbol nor a number."""
    recording = a._recording if isinstance(a, Symbol) else b._recording
    first, second = _node_of(recording, a), _node_of(recording, b)
    if first is None or second is None:
        return NotImplemented
    return Symbol(recording, recording.node(operation, first, second))


def _unary(operation, a, value=0.0):
    return Symbol(a._recording, a._recording.node(operation, a._node, value=value))


class Symbol:
    """One value of a function being recorded: an input, or what is computed from inputs."""

    __slots__ = ("_recording", "_node")

    def __init__(self, recording, node):
        self._recording, self._node = recording, node

    def __repr__(self):
        return f"mintime.Symbol(node {self._node})"

    def __bool__(self):
        raise TypeError("a mintime symbol has no truth value: the function is recorded once for every state, so it "
                        "cannot branch on one; use mintime.minimum, mintime.maximum or abs")

    __lt__ = __le__ = __gt__ = __ge__ = lambda self, other: self.__bool__()

    def __add__(self, other): return _binary("add", self, other)
    def __radd__(self, other): return _binary("add", other, self)
    def __sub__(self, other): return _binary("subtract", self, other)
    def __rsub__(self, other): return _binary("subtract", other, self)
    def __mul__(self, other): return _binary("multiply", self, other)
    def __rmul__(self, other): return _binary("multiply", other, self)
    def __truediv__(self, other): return _binary("divide", self, other)
    def __rtruediv__(self, other): return _binary("divide", other, self)
    def __neg__(self): return _unary("negate", self)
    def __pos__(self): return self
    def __abs__(self): return _unary("abs", self)

    def __pow__(self, exponent):
        if isinstance(exponent, _numbers.Real) and not isinstance(exponent, bool):
            if not _math.isfinite(exponent):
                raise ValueError(f"the exponent {exponent!r} is not a finite number")
            return _unary("power", self, float(exponent))
        if isinstance(exponent, Symbol):
            return exp(exponent * log(self))
        return NotImplemented

    def __rpow__(self, base):
        if isinstance(base, _numbers.Real) and not isinstance(base, bool):
            return exp(self * _math.log(base))
        return NotImplemented

    # NumPy's functions on arrays of symbols call these methods, element by element.
    def sqrt(self): return _unary("sqrt", self)
    def exp(self): return _unary("exp", self)
    def log(self): return _unary("log", self)
    def sin(self): return _unary("sin", self)
    def cos(self): return _unary("cos", self)
    def tan(self): return _unary("tan", self)
    def arcsin(self): return _unary("asin", self)
    def arccos(self): return _unary("acos", self)
    def arctan(self): return _unary("atan", self)
    def sinh(self): return _unary("sinh", self)
    def cosh(self): return _unary("cosh", self)
    def tanh(self): return _unary("tanh", self)
    def arctan2(self, x): return atan2(self, x)
    def square(self): return self * self
    def absolute(self): return abs(self)


def _elementwise(function, name):
    """A function of one argument for symbols, numbers and arrays or lists of either."""

    def apply(x):
        if isinstance(x, Symbol):
            return getattr(x, name)()
        if isinstance(x, (list, tuple, _np.ndarray)):
            return _np.array([apply(v) for v in _np.asarray(x, dtype=object).ravel()],
                             dtype=object).reshape(_np.shape(x))
        return function(x)

    apply.__name__ = name
    apply.__doc__ = f"{name}(x) of a symbol (recorded), a number or an array of either."
    return apply


sqrt = _elementwise(_math.sqrt, "sqrt")
exp = _elementwise(_math.exp, "exp")
log = _elementwise(_math.log, "log")
sin = _elementwise(_math.sin, "sin")
cos = _elementwise(_math.cos, "cos")
tan = _elementwise(_math.tan, "tan")
asin = _elementwise(_math.asin, "arcsin")
acos = _elementwise(_math.acos, "arccos")
atan = _elementwise(_math.atan, "arctan")
sinh = _elementwise(_math.sinh, "sinh")
cosh = _elementwise(_math.cosh, "cosh")
tanh = _elementwise(_math.tanh, "tanh")


def _two(operation, number_function, a, b):
    if isinstance(a, Symbol) or isinstance(b, Symbol):
        result = _binary(operation, a, b)
        if result is NotImplemented:
            raise TypeError(f"{operation} takes symbols and numbers, not {type(a).__name__} and {type(b).__name__}")
        return result
    return number_function(a, b)


def atan2(y, x):
    """The angle of (x, y): recorded for symbols, math.atan2 for numbers."""
    return _two("atan2", _math.atan2, y, x)


def minimum(a, b):
    """The smaller of a and b: recorded for symbols (its derivative is the smaller one's), min for numbers."""
    return _two("minimum", min, a, b)


def maximum(a, b):
    """The larger of a and b: recorded for symbols, max for numbers."""
    return _two("maximum", max, a, b)


def symbols(recording, first, count):
    """Inputs first … first + count − 1 of the recording as a NumPy array of symbols (x[0], x[1:], A @ x work)."""
    array = _np.empty(count, dtype=object)
    for i, s in enumerate(recording.inputs(first, count)):
        array[i] = s
    return array
