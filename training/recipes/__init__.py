"""Training recipes: one TOML file per shipped policy (follow.toml, sit.toml,
getup.toml) and the code that reads, checks and writes them.

A recipe holds everything a run needs besides the generic run flags (--hours,
--iterations, --run-dir, --resume, --no-export):

    policy = "sit"   # what it trains: `interscene train POLICY`, the manifest's key
    [start]          # the warm start (training.train.WarmStart)
    [task]           # options of the task dataclass (training/tasks/)
    [ppo]            # hyperparameters (training.ppo_amp.AmpPpoConfig)

Each section holds fields of its dataclass, checked against the field's type
before anything is built; a field left out keeps the dataclass's default. TOML has
no null, so the string "none" sets a field that may be None to None (e.g.
`task.iet_steps = "none"`: no interaction early termination).

`--set SECTION.KEY=VALUE` overrides one value, VALUE a TOML literal (a word that
is not one, such as a bare path, is a string). A run stores its resolved recipe
(the file with the overrides applied, plus `source`, the file's path, and
`overrides`, the items applied) in its checkpoint and as recipe.toml in its run
dir; that file is a recipe itself.
"""
from __future__ import annotations

import copy
import dataclasses
import json
import math
import tomllib
import types
import typing
from pathlib import Path

RECIPES_DIR = Path(__file__).resolve().parent
NONE = "none"  # TOML has no null
# Top-level keys besides the sections: what it trains, and (in a resolved recipe)
# where it came from.
TOP_LEVEL = ("policy", "source", "overrides")


class RecipeError(ValueError):
    """A recipe or --set item that does not fit the dataclasses; raised before any training."""


@dataclasses.dataclass
class Recipe:
    data: dict  # the resolved recipe, TOML-able: what the run stores
    values: dict[str, dict]  # section -> {field: value} converted to the fields' types


def read_recipe(path: str | Path) -> dict:
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise RecipeError(f"recipe: no file {path}") from None
    except tomllib.TOMLDecodeError as exc:
        raise RecipeError(f"recipe {path}: not valid TOML ({exc})") from None


def parse_override(item: str) -> tuple[str, str, object]:
    """`SECTION.KEY=VALUE` -> (section, key, value), VALUE read as a TOML literal,
    else taken as a string."""
    name, sep, raw = item.partition("=")
    section, dot, key = name.strip().partition(".")
    if not sep or not dot or not section or not key:
        raise RecipeError(f"--set {item!r}: expected SECTION.KEY=VALUE (e.g. task.precision_reward=0.5)")
    try:
        parsed = tomllib.loads(f"value = {raw}")
        value = parsed["value"] if list(parsed) == ["value"] else raw
    except tomllib.TOMLDecodeError:
        value = raw
    return section, key, value


def apply_overrides(data: dict, items: typing.Sequence[str]) -> dict:
    """A copy of the recipe `data` with each `SECTION.KEY=VALUE` item set, and the
    items appended to its `overrides`."""
    out = copy.deepcopy(data)
    for item in items:
        section, key, value = parse_override(item)
        table = out.setdefault(section, {})
        if not isinstance(table, dict):
            raise RecipeError(f"--set {item!r}: {section!r} is not a section of the recipe")
        table[key] = value
    if items:
        out["overrides"] = [*out.get("overrides", []), *items]
    return out


def _describe(hint) -> str:
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin in (types.UnionType, typing.Union):
        return " or ".join(_describe(a) for a in args if a is not type(None)) + f" or {NONE!r}"
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return f"an array of {_PLURAL[args[0]]}"
        if len(set(args)) == 1:
            return f"an array of {len(args)} {_PLURAL[args[0]]}"
        return f"an array of {len(args)} ({', '.join(_describe(a) for a in args)})"
    return {bool: "true/false", int: "an integer", float: "a number", str: "a string"}.get(hint, str(hint))


_PLURAL = {bool: "booleans", int: "integers", float: "numbers", str: "strings"}


def _settable(hint) -> bool:
    """Whether a TOML value can stand for a field of this type (scalars, optional
    scalars, tuples of scalars; not nested dataclasses or lists of objects)."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin in (types.UnionType, typing.Union):
        inner = [a for a in args if a is not type(None)]
        return len(inner) == 1 and len(args) == 2 and _settable(inner[0])
    if origin is tuple:
        return bool(args) and all(a is Ellipsis or a in (bool, int, float, str) for a in args)
    return hint in (bool, int, float, str)


def _convert(value, hint):
    """`value` (from TOML) as a value of type `hint`; TypeError when it is not one."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin in (types.UnionType, typing.Union):
        if value == NONE:
            return None
        return _convert(value, next(a for a in args if a is not type(None)))
    if origin is tuple:
        if not isinstance(value, list):
            raise TypeError
        elem = [args[0]] * len(value) if len(args) == 2 and args[1] is Ellipsis else list(args)
        if len(elem) != len(value):
            raise TypeError
        return tuple(_convert(v, t) for v, t in zip(value, elem))
    if isinstance(value, bool) != (hint is bool):  # TOML's true is no number, 1 no boolean
        raise TypeError
    if hint is float and isinstance(value, int):
        return float(value)
    if not isinstance(value, hint):
        raise TypeError
    return value


def settable_fields(cls) -> dict[str, object]:
    """The fields of dataclass `cls` a recipe may set, name -> type."""
    hints = typing.get_type_hints(cls)
    return {f.name: hints[f.name] for f in dataclasses.fields(cls) if f.init and _settable(hints[f.name])}


def check_section(section: str, table: dict, cls) -> dict:
    """The values of one recipe section, converted to the types of `cls`'s fields."""
    if not isinstance(table, dict):
        raise RecipeError(f"recipe: {section!r} must be a table ([{section}])")
    fields = settable_fields(cls)
    out = {}
    for key, value in table.items():
        if key not in fields:
            raise RecipeError(f"unknown key {section}.{key}: {cls.__name__} has no such field "
                              f"(known {section} keys: {', '.join(fields)})")
        try:
            out[key] = _convert(value, fields[key])
        except TypeError:
            raise RecipeError(f"{section}.{key} = {_shown(value)}: expected {_describe(fields[key])}") from None
    return out


def check_recipe(data: dict, policy: str, sections: dict[str, type]) -> Recipe:
    """Check a resolved recipe: it trains `policy`, and every key is a field of its
    section's dataclass."""
    where = f"recipe {data['source']}" if "source" in data else "recipe"
    if "policy" not in data:
        raise RecipeError(f"{where}: missing `policy = {_literal(policy)}` (the policy it trains)")
    if data["policy"] != policy:
        raise RecipeError(f"{where} trains {_shown(data['policy'])}, not {_literal(policy)}")
    unknown = [k for k in data if k not in TOP_LEVEL and k not in sections]
    if unknown:
        raise RecipeError(f"unknown key {unknown[0]!r} in the recipe (known: "
                          f"{', '.join(TOP_LEVEL)} and the sections {', '.join(sections)})")
    return Recipe(data, {s: check_section(s, data.get(s, {}), cls) for s, cls in sections.items()})


def _literal(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ("nan" if value != value else ("inf" if value > 0 else "-inf"))
    if isinstance(value, str):
        return json.dumps(value)  # JSON's string escapes are TOML basic-string escapes
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_literal(v) for v in value) + "]"
    raise RecipeError(f"recipe: {value!r} has no TOML form")


def _shown(value) -> str:
    """`value` as the recipe would write it, for messages."""
    try:
        return _literal(value)
    except RecipeError:
        return repr(value)


def dump_recipe(data: dict) -> str:
    """TOML text of a recipe (tomllib reads it back to `data`)."""
    lines = [f"{k} = {_literal(v)}" for k, v in data.items() if not isinstance(v, dict)]
    for section, table in data.items():
        if isinstance(table, dict):
            lines += ["", f"[{section}]"] + [f"{k} = {_literal(v)}" for k, v in table.items()]
    return "\n".join(lines) + "\n"
