"""The README's configuration reference, generated from the code.

    python docs/settings_table.py           # print the table (Markdown)
    python docs/settings_table.py --write   # replace the table in README.md
    python docs/settings_table.py --check   # exit 1 when README.md's table is not the printed one

Rows come from two places:
- `services.config.Settings`: one row per field, in declaration order. The variable
  name is the one `Settings.from_env` passes for that field (read from its source, so
  REDIS_URL and INTERSCENE_QUOTAS come out right), the default is `Settings()`'s value
  and the meaning is `services.config.FIELD_HELP[field]`.
- `OTHER_VARIABLES` below: the INTERSCENE_* variables that modules read with
  os.environ themselves, outside Settings.

The README holds the output between `<!-- settings:start -->` and
`<!-- settings:end -->`; tests/test_docs.py fails when the two differ, when a
Settings field has no FIELD_HELP line, and when an INTERSCENE_* variable in the code
is missing from the README.
"""
from __future__ import annotations

import ast
import dataclasses
import inspect
import sys
import textwrap
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
README = REPO / "README.md"
START = "<!-- settings:start -->"
END = "<!-- settings:end -->"

if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

# (variable, default as shown, the files that read it (", "-separated), meaning)
OTHER_VARIABLES: tuple[tuple[str, str, str, str], ...] = (
    ("INTERSCENE_MESH_ROOT", "(empty)", "simulation/meshes.py",
     "Root of `{\"path\": ...}` meshes; when set it overrides `INTERSCENE_MESH_DIR`."),
    ("INTERSCENE_MESH_MAX_BYTES", "`20971520`", "simulation/meshes.py",
     "Largest mesh file or decoded mesh, bytes (20 MiB), checked before parsing."),
    ("INTERSCENE_MESH_MAX_FACES", "`200000`", "simulation/meshes.py",
     "Most faces of one mesh, checked from the header where the format allows and after parsing."),
    ("INTERSCENE_API_WORKERS", "`1`", "api/app.py",
     "uvicorn worker processes of `interscene serve`."),
    ("INTERSCENE_ACCESS_LOG", "`1`", "api/app.py",
     "`0`, `false` or `no` turns the API's access log off."),
    ("INTERSCENE_LOG_LEVEL", "`INFO`", "api/app.py, worker/main.py, services/webhooks.py",
     "Log level of `interscene serve`, `interscene worker` and `interscene webhooks`."),
    ("INTERSCENE_SSE_POLL_S", "`0.25`", "api/preview.py",
     "How often the events stream (`GET /v1/jobs/{id}/events`) reads the job record, s."),
    ("INTERSCENE_SSE_HEARTBEAT_S", "`15`", "api/preview.py",
     "The events stream sends a comment line after this long without an event, s."),
    ("INTERSCENE_SSE_MAX_S", "`300`", "api/preview.py",
     "The events stream ends after this long (EventSource reconnects by itself), s."),
    ("INTERSCENE_WEB_DIR", "`<repo>/web/dist`", "api/preview.py",
     "The built preview page served at `/preview`."),
    ("INTERSCENE_EXAMPLES_DIR", "`<repo>/examples`", "api/preview.py",
     "The example scenes and instructions of `GET /v1/examples` (the preview's list)."),
    ("INTERSCENE_MODELS_DIR", "`models`", "worker/pipeline.py",
     "Directory of the ONNX policies and their `manifest.json`, relative to the working directory."),
    ("INTERSCENE_EXACT_OBS", "(empty)", "worker/pipeline.py",
     "Set and not `0`: observations from the numpy forward kinematics "
     "(`simulation.observations.body_states`) instead of MuJoCo's own; slower, same values."),
    ("INTERSCENE_API_KEY", "(empty)", "interscene/client.py",
     "API key of `interscene.client.Client` / `AsyncClient` and `interscene submit` when none is given."),
    ("INTERSCENE_SERVER", "`http://127.0.0.1:8000`", "interscene/client.py",
     "Server of `interscene submit` when `--server` is not given."),
)


def env_names() -> dict[str, str]:
    """Settings field -> the environment variable `Settings.from_env` reads for it."""
    from services.config import Settings

    tree = ast.parse(textwrap.dedent(inspect.getsource(Settings.from_env)))
    out: dict[str, str] = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "cls":
            for kw in node.keywords:
                call = kw.value
                if (isinstance(call, ast.Call) and call.args and isinstance(call.args[0], ast.Constant)
                        and isinstance(call.args[0].value, str)):
                    out[kw.arg] = call.args[0].value
    return out


def _default(value) -> str:
    if isinstance(value, bool):
        return "`true`" if value else "`false`"
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if value in ("", ()):
        return "(empty)"
    return f"`{value}`"


def rows() -> list[tuple[str, str, str, str]]:
    """(variable, default, read by, meaning) for every documented variable."""
    from services.config import FIELD_HELP, Settings

    names = env_names()
    defaults = Settings()
    out = []
    problems = []
    for f in dataclasses.fields(Settings):
        if f.name not in names:
            problems.append(f"Settings.{f.name} is not read in Settings.from_env")
            continue
        if f.name not in FIELD_HELP:
            problems.append(f"Settings.{f.name} has no description in services.config.FIELD_HELP")
            continue
        out.append((names[f.name], _default(getattr(defaults, f.name)), f"`Settings.{f.name}`",
                    FIELD_HELP[f.name]))
    for name, default, paths, meaning in OTHER_VARIABLES:
        for path in paths.split(", "):
            if name not in (REPO / path).read_text():
                problems.append(f"{name} is documented as read by {path}, which does not mention it")
        out.append((name, default, ", ".join(f"`{p}`" for p in paths.split(", ")), meaning))
    if problems:
        raise SystemExit("settings table: " + "; ".join(problems))
    return out


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def markdown() -> str:
    lines = ["| variable | default | read by | meaning |", "| --- | --- | --- | --- |"]
    for name, default, where, meaning in rows():
        lines.append(f"| `{name}` | {_cell(default)} | {where} | {_cell(meaning)} |")
    return "\n".join(lines) + "\n"


def readme_table(text: str) -> str | None:
    """The text between the markers (without them), or None without both markers."""
    if START not in text or END not in text:
        return None
    return text.split(START, 1)[1].split(END, 1)[0].strip("\n") + "\n"


def replace_table(text: str, table: str) -> str:
    head, rest = text.split(START, 1)
    _, tail = rest.split(END, 1)
    return f"{head}{START}\n{table}{END}{tail}"


def main(argv: list[str]) -> int:
    table = markdown()
    if "--write" in argv:
        text = README.read_text()
        if readme_table(text) is None:
            print(f"README.md has no {START} / {END} markers", file=sys.stderr)
            return 1
        README.write_text(replace_table(text, table))
        return 0
    if "--check" in argv:
        if readme_table(README.read_text()) != table:
            print("README.md's settings table differs from `python docs/settings_table.py`; "
                  "run `python docs/settings_table.py --write`", file=sys.stderr)
            return 1
        return 0
    sys.stdout.write(table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
