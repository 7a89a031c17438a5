"""The pipeline's subpackages import only those below them, and no module imports itself in a circle."""

import ast

import pytest

from paths import ROOT

PACKAGE = ROOT / "workflow" / "hcs_pipeline"
#: From the bottom up: a module may import its own subpackage's modules and those of the layers below.
LAYERS = ("config", "rundata", "engine", "analysis", "transport", "instability", "report")


def _module(path, package):
    parts = path.relative_to(package).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path, package=PACKAGE):
    """The hcs_pipeline modules the module at ``path`` imports (dotted, without the package's name)."""
    module, is_package = _module(path, package), path.name == "__init__.py"
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level:
            here = module.split(".") if is_package else module.split(".")[:-1]
            base = ".".join(here[: len(here) - node.level + 1])
            if node.module:
                yield f"{base}.{node.module}".lstrip(".")
            else:  # from . import a, b: modules of the package
                yield from (f"{base}.{a.name}".lstrip(".") for a in node.names)
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("hcs_pipeline."):
            yield node.module.removeprefix("hcs_pipeline.")
        elif isinstance(node, ast.Import):
            yield from (a.name.removeprefix("hcs_pipeline.") for a in node.names if a.name.startswith("hcs_pipeline."))


def graph(package=PACKAGE):
    return {_module(p, package): set(imports(p, package)) for p in package.rglob("*.py") if p.name != "__init__.py"}


def upward_imports(edges):
    rank = {layer: i for i, layer in enumerate(LAYERS)}
    return sorted(
        (source, target)
        for source, targets in edges.items()
        for target in targets
        if rank[target.split(".")[0]] > rank[source.split(".")[0]]
    )


def circles(edges):
    found, state = [], {}

    def visit(node, path):
        state[node] = "open"
        for target in sorted(edges.get(node, ())):
            if state.get(target) == "open":
                found.append(path[path.index(target) :] + [target])
            elif target not in state:
                visit(target, path + [target])
        state[node] = "done"

    for node in sorted(edges):
        if node not in state:
            visit(node, [node])
    return found


def test_every_module_lies_in_a_layer():
    assert {module.split(".")[0] for module in graph()} == set(LAYERS)
    assert not list(PACKAGE.glob("[!_]*.py")), "a module beside the subpackages belongs in one of them"


def test_no_module_imports_a_layer_above_its_own():
    assert upward_imports(graph()) == []


def test_no_module_imports_itself_in_a_circle():
    assert circles(graph()) == []


def test_theory_does_not_import_the_pipeline():
    for path in (ROOT / "theory").rglob("*.py"):
        assert "hcs_pipeline" not in path.read_text(), path


def test_the_checks_see_an_upward_import_and_a_circle():
    # the power of the tests above: the real graph with one import added upwards, and one closing a circle
    edges = graph()
    with_upward = {**edges, "config.settings": edges["config.settings"] | {"analysis.compare"}}
    assert upward_imports(with_upward) == [("config.settings", "analysis.compare")]
    with_circle = {**edges, "config.contact": edges["config.contact"] | {"config.settings"}}
    assert circles(with_circle)


@pytest.mark.parametrize(
    "line, expected",
    [("from ..config.box import X", ["config.box"]), ("from . import box, contact", ["config.box", "config.contact"])],
)
def test_relative_imports_are_resolved_from_the_module(tmp_path, line, expected):
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "settings.py").write_text(line + "\n")
    assert list(imports(tmp_path / "config" / "settings.py", tmp_path)) == expected
