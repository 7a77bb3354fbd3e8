"""What the compiled core (sixmat._core) takes from Python: the exception
classes, the declared keys of an entity written in Python, and TOML text of
the values World.load's `set` gives."""
import hashlib
import inspect
import json
import math
import numbers
import sys
import types
from collections.abc import Mapping

import numpy as np


class Error(Exception):
    """Base of sixmat's exceptions."""


class WorldError(Error, ValueError):
    """Bad input: a world file, an override, a checkpoint, a value set.
    The message is the command line's: one line per problem, each naming
    file:line:col (or entity and particle); `messages` holds the lines."""

    def __init__(self, message):
        super().__init__(message)
        self.messages = str(message).splitlines()


class Diverged(Error, RuntimeError):
    """The run failed while stepping: the message names step, entity,
    particle and likely cause, as `sixmat run` prints it. The world's state
    is that of the last whole step."""


class ClosedError(Error, ValueError):
    """A World used after close()."""


class Param:
    """A declared key of an entity written in Python, with its checks:
    params = {"push": sixmat.Param(0.1, min=0, max=1, unit="1/step", help="...")}.
    Its type follows the default: bool, int, float, str or a list of numbers."""

    def __init__(self, default, *, min=None, max=None, choices=None, unit="", help=""):
        self.default, self.min, self.max = default, min, max
        self.choices, self.unit, self.help = choices, unit, help


class PythonEntity:
    """A base for entities written in Python (docs/python.md section 4). The
    module needs none of it: any class with particle_count, initial_state,
    react and remember will do.

    Class attributes: params ({key: default or Param}), version (kept by
    checkpoints). The instance is made with the checked values as a dict."""

    params = {}
    version = "0"
    particle_count = 0

    def __init__(self, values):
        self.values = dict(values)

    def initial_state(self):
        raise NotImplementedError("initial_state() must return {'p0': (n, 3), 'd': (n,) or a number, ...}")

    def react(self, ctx):
        return np.zeros((self.particle_count, 3))

    def remember(self, ctx):
        return ctx.m


for _cls in (Error, WorldError, Diverged, ClosedError, Param, PythonEntity):
    _cls.__module__ = "sixmat"  # where users meet them

# ParamType of sixmat/params.h.
_NUMBER, _INTEGER, _STRING, _BOOLEAN, _LIST = 0, 1, 2, 3, 4
_LARGEST = sys.float_info.max


def _key(entity, key, p):
    if not isinstance(p, Param):
        p = Param(p)
    d = p.default
    number, text, values = 0.0, "", []
    if isinstance(d, bool):
        kind, number = _BOOLEAN, 1.0 if d else 0.0
    elif isinstance(d, numbers.Integral):
        kind, number = _INTEGER, float(d)
    elif isinstance(d, numbers.Real):
        kind, number = _NUMBER, float(d)
    elif isinstance(d, str):
        kind, text = _STRING, d
    elif isinstance(d, (list, tuple, np.ndarray)) and all(isinstance(x, numbers.Real) for x in d):
        kind, values = _LIST, [float(x) for x in d]
    else:
        raise TypeError(f"entity '{entity}': key '{key}' has the default {d!r}; "
                        "defaults are bool, int, float, str or a list of numbers")
    low = -_LARGEST if p.min is None else float(p.min)
    high = _LARGEST if p.max is None else float(p.max)
    choices = "|".join(p.choices) if p.choices else ""
    return (str(key), kind, number, text, values, low, high, choices, str(p.unit), str(p.help))


def _code_digest(code, h):
    """Feeds a code object's instructions, names and constants to `h`
    (nested code objects too); not marshal, whose bytes vary with reference
    counts between processes."""
    h.update(code.co_code)
    h.update(repr((code.co_names, code.co_varnames, code.co_freevars)).encode())
    for c in code.co_consts:
        if isinstance(c, types.CodeType):
            _code_digest(c, h)
        else:
            h.update(repr(c).encode())


def _compiled_fingerprint(cls):
    """A digest of the class's compiled code and plain attributes, bases
    included: for a class whose source cannot be read (python -c, exec),
    another class under the same name then differs all the same."""
    h = hashlib.sha256()
    for klass in getattr(cls, "__mro__", (cls,)):
        if klass is object:
            continue
        h.update(f"{klass.__module__}.{klass.__qualname__}".encode())
        for name, value in sorted(vars(klass).items()):
            fn = getattr(value, "__func__", value)
            code = getattr(fn, "__code__", None)
            h.update(name.encode())
            if isinstance(code, types.CodeType):
                _code_digest(code, h)
            elif isinstance(value, (bool, int, float, str, tuple, list, dict, type(None))):
                h.update(repr(value).encode())
    return h.hexdigest()


def _code_of(cls):
    """The source of the class's module (or of the class): a checkpoint
    refuses to go on with other code. Without a source, a digest of the
    compiled code stands for it."""
    for target in (inspect.getmodule(cls), cls):
        try:
            return f"{cls.__module__}.{cls.__qualname__}\n" + inspect.getsource(target)
        except (OSError, TypeError):
            continue
    return f"{cls.__module__}.{cls.__qualname__}\n<no source; compiled code {_compiled_fingerprint(cls)}>"


def entity_spec(entity, cls):
    """(keys, version, code) of the class given for [[entity]] `entity`."""
    if not callable(cls):
        raise TypeError(f"entities['{entity}'] must be a class (or a callable taking the values), "
                        f"not {type(cls).__name__}")
    params = getattr(cls, "params", None) or {}
    if not isinstance(params, Mapping):
        raise TypeError(f"entity '{entity}': {getattr(cls, '__qualname__', cls)!s}.params must be a dict")
    keys = [_key(entity, k, p) for k, p in params.items()]
    return keys, str(getattr(cls, "version", "0")), _code_of(cls)


def toml_value(v):
    """TOML text of a Python value for an override (set={"entity.roller.yaw": 5.0})."""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False).replace("\x7f", "\\u007f")
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise TypeError(f"set: {v!r} ({type(v).__name__}) has no TOML value; give a bool, number, str or list")
