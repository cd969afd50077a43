"""Issue 24's rule, checked from the source: no grasp planner module names an object type.

Every name and string literal in ``services/grasp`` (the planners, the stage, the quality model) is read from its
syntax tree, docstrings and comments left out (they may give a mug's rim as an example; the code may not), and none
may be the name or a synonym of an object type of the world (``anypart.robot.objects.families``, trained and held-out
types alike). Imported names are left out (``torch`` is also a flashlight's synonym)."""
from __future__ import annotations

import ast
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _code_words(source: str) -> str:
    tree = ast.parse(source)
    docstrings, modules = set(), set()
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)) and body and \
                isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
            docstrings.add(id(body[0].value))
        if isinstance(node, ast.Import):
            modules |= {(a.asname or a.name).split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):  # names defined elsewhere (setup_torch)
            modules |= {a.asname or a.name for a in node.names}
    words = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docstrings:
            words.append(node.value)
        elif isinstance(node, ast.Name) and node.id not in modules:
            words.append(node.id)
        elif isinstance(node, ast.Attribute):
            words.append(node.attr)
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            words.append(node.name)
        elif isinstance(node, ast.arg):
            words.append(node.arg)
        elif isinstance(node, ast.alias) and node.asname:
            words.append(node.asname)
    return " ".join(w.replace("_", " ") for w in words).lower()


def _type_words() -> set[str]:
    from anypart.lite.vocabulary import type_names
    from anypart.robot.objects.families import FAMILIES

    return {n.lower() for t in FAMILIES for n in type_names(t)}


def test_the_word_check_finds_a_type_name_in_code_and_not_in_a_docstring():
    words = _type_words()
    code = _code_words('"""A mug\'s rim."""\nimport torch\nMUG_RIM_M = 0.01  # a mug\nx = torch.zeros(1)\n')
    assert "mug" in words and re.search(r"\bmug\b", code) and not re.search(r"\btorch\b", code)
    assert not re.search(r"\bmug\b", _code_words('"""A mug."""\nRIM_M = 0.01  # a mug\n'))


def test_no_planner_module_names_an_object_type():
    words = _type_words()
    assert len(words) >= 47  # every type's name at the least
    found = {}
    for path in sorted((ROOT / "services" / "grasp").rglob("*.py")):
        code = _code_words(path.read_text())
        hits = sorted(w for w in words if re.search(r"\b" + re.escape(w) + r"s?\b", code))
        if hits:
            found[str(path.relative_to(ROOT))] = hits
    assert not found, f"planner code names object types: {found}"
