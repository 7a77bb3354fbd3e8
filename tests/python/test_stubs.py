"""The type stubs of the compiled core (python/sixmat/_core.pyi) parse, name
exactly the module's public names, classes and members, and give each
function the parameters of its binding (read from the pybind11 signature in
its docstring): names, defaults and keyword-only ones. py.typed lies beside
them, and no parameter is typed plainly `object`."""
import ast
import inspect
import pathlib
import re

import sixmat
from sixmat import _core

HERE = pathlib.Path(_core.__file__).parent
STUB = ast.parse((HERE / "_core.pyi").read_text())


def public(names):
    return {n for n in names if not n.startswith("_")}


def stub_members():
    classes, functions = {}, {}
    for node in STUB.body:
        if isinstance(node, ast.ClassDef):
            members = {}
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    decorators = [ast.unparse(d) for d in item.decorator_list]
                    if any(d.endswith(".setter") for d in decorators):
                        members[item.name] = ("property", True)
                    elif "property" in decorators:
                        members.setdefault(item.name, ("property", False))
                    else:
                        members[item.name] = ("staticmethod" if "staticmethod" in decorators else "method", item)
            classes[node.name] = members
        elif isinstance(node, ast.FunctionDef):
            functions[node.name] = node
    return classes, functions


def split_top(text):
    """Splits a parameter list at its top-level commas."""
    parts, depth, start, quote = [], 0, 0, None
    for i, c in enumerate(text):
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(text[start:i].strip())
            start = i + 1
    if text[start:].strip():
        parts.append(text[start:].strip())
    return parts


def binding_params(obj, name):
    """(positional names, keyword-only names, names with defaults, *args) of a binding."""
    doc = obj.__doc__ or ""
    m = re.match(rf"{re.escape(name)}\((.*)\) -> ", doc.splitlines()[0])
    assert m, f"{name}: no pybind11 signature in {doc[:80]!r}"
    positional, keyword, defaults, star = [], [], set(), False
    kw_only = False
    for p in split_top(m.group(1)):
        if p == "*":
            kw_only = True
            continue
        if p.startswith("*"):
            star = True
            continue
        pname = p.split(":")[0].split("=")[0].strip()
        if "=" in p:
            defaults.add(pname)
        (keyword if kw_only else positional).append(pname)
    return positional, keyword, defaults, star


def stub_params(fn):
    a = fn.args
    positional = [x.arg for x in a.posonlyargs + a.args]
    keyword = [x.arg for x in a.kwonlyargs]
    defaults = set(positional[len(positional) - len(a.defaults):]) if a.defaults else set()
    defaults |= {x.arg for x, d in zip(a.kwonlyargs, a.kw_defaults) if d is not None}
    return positional, keyword, defaults, a.vararg is not None


def check_same(where, stub_fn, obj, name, is_static):
    pos, kw, defaults, star = binding_params(obj, name)
    spos, skw, sdefaults, sstar = stub_params(stub_fn)
    if not is_static:
        assert spos and spos[0] == "self", f"{where}: the stub's first parameter is not self"
        spos = spos[1:]
        pos = pos[1:]  # pybind11 names the instance self (or arg0)
    assert (spos, skw, sdefaults, sstar) == (pos, kw, defaults, star), \
        f"{where}: stub ({spos}, *{skw}, defaults {sorted(sdefaults)}) != binding ({pos}, *{kw}, defaults {sorted(defaults)})"
    for arg in stub_fn.args.args + stub_fn.args.kwonlyargs:
        if arg.annotation is not None:
            assert ast.unparse(arg.annotation) != "object", f"{where}: '{arg.arg}' is typed object"
    assert stub_fn.returns is not None, f"{where}: no return type"


def test_py_typed_and_the_stub_lie_beside_the_module():
    assert (HERE / "py.typed").is_file()
    assert (HERE / "_core.pyi").is_file()


def test_the_stub_names_exactly_the_modules_names():
    classes, functions = stub_members()
    module_names = public(dir(_core))
    assert public(set(classes) | set(functions)) == module_names
    for name in public(dir(_core)):
        obj = getattr(_core, name)
        if inspect.isclass(obj):
            assert name in classes, f"{name} is a class in the module, not in the stub"
        else:
            assert name in functions, f"{name} is a function in the module, not in the stub"
    # And every name the package exports from its core.
    assert {n for n in sixmat.__all__ if hasattr(_core, n)} <= module_names


def test_every_member_and_its_parameters_match():
    classes, functions = stub_members()
    for cname, members in classes.items():
        cls = getattr(_core, cname)
        real = {k: v for k, v in vars(cls).items() if not k.startswith("_") or k in ("__enter__", "__exit__")}
        stub_names = {k for k in members if not k.startswith("_") or k in ("__enter__", "__exit__")}
        assert stub_names == set(real), f"{cname}: stub {sorted(stub_names ^ set(real))} differ"
        for k, v in real.items():
            kind, detail = members[k]
            where = f"{cname}.{k}"
            if isinstance(v, property):
                assert kind == "property", f"{where} is a property, the stub says {kind}"
                assert detail == (v.fset is not None), f"{where}: settable is {v.fset is not None} in the module"
            elif isinstance(v, staticmethod):
                assert kind == "staticmethod", f"{where} is a static method, the stub says {kind}"
                check_same(where, detail, v.__func__, k, True)
            else:
                assert kind == "method", f"{where} is a method, the stub says {kind}"
                check_same(where, detail, v, k, False)
    for fname, fn in functions.items():
        check_same(fname, fn, getattr(_core, fname), fname, True)
