"""The README and docs/ against the code.

- the README's configuration table is exactly what `python docs/settings_table.py`
  prints (from services.config.Settings, FIELD_HELP and the variables modules read
  themselves);
- every INTERSCENE_* variable the code mentions is in the README;
- the README stays a user's page: at most 300 lines;
- every relative link in README.md and docs/*.md points at a file that exists.
"""
from __future__ import annotations

import dataclasses
import importlib.util
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
CODE_PACKAGES = ("simulation", "services", "worker", "api", "planner", "interscene", "training", "bench")
VARIABLE = re.compile(r"INTERSCENE_[A-Z0-9_]+")
MAX_README_LINES = 300


def _settings_table():
    spec = importlib.util.spec_from_file_location("settings_table", REPO / "docs" / "settings_table.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def code_variables() -> dict[str, list[str]]:
    """INTERSCENE_* name -> the files (relative) that mention it."""
    found: dict[str, list[str]] = {}
    for pkg in CODE_PACKAGES:
        for path in sorted((REPO / pkg).rglob("*.py")):
            for name in set(VARIABLE.findall(path.read_text(errors="replace"))):
                found.setdefault(name, []).append(str(path.relative_to(REPO)))
    return found


def test_every_settings_field_has_a_description():
    from services.config import FIELD_HELP, Settings

    fields = {f.name for f in dataclasses.fields(Settings)}
    assert not fields - set(FIELD_HELP), (
        f"Settings fields without a line in services.config.FIELD_HELP: {sorted(fields - set(FIELD_HELP))}")
    assert not set(FIELD_HELP) - fields, f"FIELD_HELP names no such field: {sorted(set(FIELD_HELP) - fields)}"


def test_every_settings_field_is_read_from_the_environment():
    from services.config import Settings

    names = _settings_table().env_names()
    missing = [f.name for f in dataclasses.fields(Settings) if f.name not in names]
    assert not missing, f"Settings.from_env does not read: {missing}"


def test_readme_settings_table_is_the_generated_one():
    st = _settings_table()
    text = README.read_text()
    current = st.readme_table(text)
    assert current is not None, f"README.md lacks the {st.START} / {st.END} markers"
    expected = st.markdown()
    assert current == expected, (
        "README.md's configuration table is stale: run `python docs/settings_table.py --write`\n"
        + "\n".join(sorted(set(expected.splitlines()) ^ set(current.splitlines()))))


def test_every_variable_the_code_reads_is_in_the_readme():
    text = README.read_text()
    missing = {name: files for name, files in code_variables().items()
               if not re.search(re.escape(name) + r"(?![A-Z0-9_])", text)}
    assert not missing, (
        "INTERSCENE_* variables in the code but not in README.md (add them to services.config.FIELD_HELP "
        "or docs/settings_table.py:OTHER_VARIABLES, then `python docs/settings_table.py --write`): "
        + "; ".join(f"{n} ({', '.join(f)})" for n, f in sorted(missing.items())))


def test_every_variable_in_the_table_is_in_the_code():
    st = _settings_table()
    in_code = set(code_variables())
    documented = {row[0] for row in st.rows() if row[0].startswith("INTERSCENE_")}
    assert not documented - in_code, f"documented but read nowhere: {sorted(documented - in_code)}"


def test_readme_is_short():
    n = len(README.read_text().splitlines())
    assert n <= MAX_README_LINES, (
        f"README.md has {n} lines (at most {MAX_README_LINES}): move detail into docs/")


LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def _relative_links(path: Path) -> list[str]:
    text = path.read_text()
    text = re.sub(r"```.*?```", "", text, flags=re.S)  # code blocks hold no links
    out = []
    for target in LINK.findall(text):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
            continue  # http:, https:, mailto: ... and anchors within the page
        out.append(target)
    return out


@pytest.mark.parametrize("doc", [README, *sorted((REPO / "docs").glob("*.md"))],
                         ids=lambda p: str(p.relative_to(REPO)))
def test_relative_links_point_at_files(doc: Path):
    links = _relative_links(doc)
    broken = [t for t in links if not (doc.parent / t.split("#", 1)[0]).exists()]
    assert not broken, f"{doc.relative_to(REPO)}: links to missing files: {broken}"


def test_readme_links_something():
    assert len(_relative_links(README)) >= 6  # the docs/ pages at least; guards the link parser
