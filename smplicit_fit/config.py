"""TOML files into dataclasses, strictly: an unknown key or a wrong type is a one-line error naming the key.

Used for training configs and fitting recipes, so that a user's edited copy fails early and clearly.
"""
import dataclasses
import tomllib
import typing

from .errors import InputError


def _type_name(tp) -> str:
    return getattr(tp, "__name__", str(tp))


def _convert(value, tp, where: str):
    origin = typing.get_origin(tp)
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            raise InputError(f"{where}: expected a table, got {type(value).__name__}")
        return from_dict(tp, value, where)
    if origin is list:
        (item,) = typing.get_args(tp)
        if not isinstance(value, list):
            raise InputError(f"{where}: expected a list, got {type(value).__name__}")
        return [_convert(v, item, f"{where}[{i}]") for i, v in enumerate(value)]
    if origin is dict:
        key_type, item = typing.get_args(tp)
        if not isinstance(value, dict):
            raise InputError(f"{where}: expected a table, got {type(value).__name__}")
        return {k: _convert(v, item, f"{where}.{k}") for k, v in value.items()}
    if origin is typing.Union or origin is getattr(__import__("types"), "UnionType", None):
        options = [a for a in typing.get_args(tp) if a is not type(None)]
        if value is None:
            return None
        for option in options:
            try:
                return _convert(value, option, where)
            except InputError:
                continue
        raise InputError(f"{where}: expected {' or '.join(_type_name(o) for o in options)}, got {value!r}")
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InputError(f"{where}: expected a number, got {value!r}")
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise InputError(f"{where}: expected an integer, got {value!r}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise InputError(f"{where}: expected true or false, got {value!r}")
        return value
    if tp is str:
        if not isinstance(value, str):
            raise InputError(f"{where}: expected a string, got {value!r}")
        return value
    return value


def from_dict(cls, data: dict, where: str = ""):
    """An instance of dataclass `cls` from a dict; keys are checked against the fields."""
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls)}
    for key in data:
        if key not in names:
            known = ", ".join(sorted(names))
            raise InputError(f"unknown key {where + '.' if where else ''}{key} (known here: {known})")
    values = {}
    for f in dataclasses.fields(cls):
        path = f"{where}.{f.name}" if where else f.name
        if f.name in data:
            values[f.name] = _convert(data[f.name], hints[f.name], path)
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise InputError(f"missing key {path}")
    return cls(**values)


def read_toml(path: str) -> dict:
    """The parsed TOML file; a missing or malformed file is a one-line InputError."""
    try:
        with open(path, "rb") as handle:
            return tomllib.load(handle)
    except FileNotFoundError:
        raise InputError(f"file not found: {path}")
    except tomllib.TOMLDecodeError as error:
        raise InputError(f"{path} is not valid TOML: {error}")


def load_toml(path: str, cls):
    """An instance of dataclass `cls` from a TOML file, checked key by key."""
    data = read_toml(path)
    try:
        return from_dict(cls, data)
    except InputError as error:
        raise InputError(f"{path}: {error}")
