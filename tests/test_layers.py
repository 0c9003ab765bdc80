"""The layers import only downward: core < declarations/evaluation/tables/figures/API < cli.

Checked on the import graph: every ``import`` of every module (inside
functions too, where the lazy imports live), followed transitively through
rotframe's own modules, with modules found the way Python finds them (so
the check holds for editable and ordinary installs alike).
"""

import ast
import importlib.util
import os
import pkgutil

import pytest

import rotframe
import rotframe.cli
import rotframe.commands
import rotframe.core


def _module_names(package) -> list[str]:
    names = [package.__name__]
    for info in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
        names.append(info.name)
    return names


def _statements(name: str):
    """(module, names imported from it) for every import statement of module ``name``,
    anywhere in it (inside functions too), with absolute module names; None if it is
    not a Python source file."""
    spec = importlib.util.find_spec(name)
    if spec is None or spec.origin is None or not spec.origin.endswith(".py"):
        return None
    tree = ast.parse(open(spec.origin, encoding="utf-8").read())
    package = name if spec.submodule_search_locations else name.rpartition(".")[0]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(alias.name, []) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                prefix = ".".join(base + ([node.module] if node.module else []))
            else:
                prefix = node.module
            out.append((prefix, [alias.name for alias in node.names]))
    return out


def _imports(name: str) -> set[str]:
    """Absolute names of everything module ``name`` imports, anywhere in it."""
    out = set()
    for prefix, names in _statements(name) or ():
        out.add(prefix)
        for alias in names:  # `from rotframe import tables` imports a module
            candidate = f"{prefix}.{alias}"
            if candidate.startswith("rotframe") and _is_module(candidate):
                out.add(candidate)
    return out


def _is_module(name: str) -> bool:
    parent = importlib.util.find_spec(name.rpartition(".")[0])
    if parent is None or parent.submodule_search_locations is None:
        return False  # a name inside a module, not a submodule
    return importlib.util.find_spec(name) is not None


def reachable(start: list[str]) -> set[str]:
    """Every module imported from ``start``, following rotframe's own modules."""
    seen, todo = set(), list(start)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        for target in _imports(name):
            if target.startswith("rotframe") and target not in seen:
                todo.append(target)
            else:
                seen.add(target)
    return seen


def _hits(modules: set[str], forbidden: tuple[str, ...]) -> set[str]:
    return {m for m in modules if any(m == f or m.startswith(f + ".") for f in forbidden)}


def test_the_graph_is_seen():
    """The checker finds known edges (so an empty result below means something)."""
    assert "rotframe.core.uniform" in reachable(["rotframe.core.fall"])
    assert "typer" in reachable(["rotframe.cli.app"])
    assert "numpy" in reachable(["rotframe.core._backend"])  # the lazy import inside namespace()


CORE_FORBIDDEN = ("rotframe.cli", "rotframe.commands", "rotframe.declare", "rotframe.evaluate", "rotframe.api",
                  "rotframe.tables", "rotframe.figures", "rotframe.parsing", "typer", "click", "rich", "pint",
                  "matplotlib", "plotext")


def test_core_imports_no_command_line_units_or_plotting():
    core = reachable(_module_names(rotframe.core))
    assert _hits(core, CORE_FORBIDDEN) == set()


def test_only_the_core_and_the_pendulum_integration_may_use_scipy():
    core = reachable([m for m in _module_names(rotframe.core) if m != "rotframe.core.pendulum"])
    assert _hits(core, ("scipy",)) == set()


@pytest.mark.parametrize("layer", ["rotframe.declare", "rotframe.evaluate", "rotframe.tables", "rotframe.figures",
                                   "rotframe.parsing", "rotframe.formats", "rotframe.commands"])
def test_the_middle_layers_do_not_import_the_command_line(layer):
    start = _module_names(rotframe.commands) if layer == "rotframe.commands" else [layer]
    assert _hits(reachable(start), ("rotframe.cli", "typer", "click", "plotext")) == set()


# ── the import graph has no cycle and is layered, lazy imports included ─────

def _edges(name: str) -> set[str]:
    """rotframe's modules that module ``name`` imports anywhere in its text (inside
    functions too). ``from rotframe import tables`` is an edge to rotframe.tables, not to
    the package ``rotframe`` (whose __init__ Python runs anyway as every submodule's parent)."""
    out = set()
    for prefix, names in _statements(name):
        modules = [f"{prefix}.{alias}" for alias in names
                   if prefix.startswith("rotframe") and _is_module(f"{prefix}.{alias}")]
        out.update(modules)
        if not names or len(modules) < len(names):
            out.add(prefix)
    return {m for m in out if m == "rotframe" or m.startswith("rotframe.")}


def import_graph() -> dict[str, set[str]]:
    names = sorted({n for package in (rotframe, rotframe.commands, rotframe.core, rotframe.cli)
                    for n in _module_names(package)})
    graph = {name: _edges(name) for name in names}
    # What is imported by name at run time (importlib), which the text does not show:
    from rotframe.registry import REGISTRY

    graph["rotframe.commands"] |= {entry.module for entry in REGISTRY if entry.declared}  # commands.get
    graph["rotframe"] |= {entry.function.partition(":")[0] for entry in REGISTRY if entry.function}
    graph["rotframe.core"] |= {f"rotframe.core.{name}" for name in rotframe.core._SUBMODULES}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[set[str]]:
    """The strongly connected components of more than one module (Tarjan), and self-loops."""
    index, low, stack, on_stack, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in graph:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.add(w)
                if w == v:
                    break
            if len(component) > 1 or v in graph.get(v, ()):
                out.append(component)

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def _layer(name: str) -> int:
    if name == "rotframe.__main__":  # `python -m rotframe` runs the command line
        return 2
    if name == "rotframe.cli" or name.startswith("rotframe.cli."):
        return 2
    if name == "rotframe.core" or name.startswith("rotframe.core."):
        return 0
    return 1


def test_the_cycle_finder_finds_a_cycle():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [{"a", "b", "c"}]
    assert cycles({"a": {"a"}}) == [{"a"}]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_the_graph_sees_lazy_imports():
    graph = import_graph()
    assert "rotframe.cli.batch" in graph["rotframe.cli.run"]  # imported inside run_numeric
    assert "rotframe.figures" in graph["rotframe.api"]  # inside Result.plot
    assert "rotframe.commands.fall" in graph["rotframe.commands"]  # commands.get, by name
    assert len(graph) > 40


def test_no_import_cycles_lazy_imports_included():
    assert cycles(import_graph()) == []


def test_layers_import_only_downward():
    """cli -> rotframe (api, commands, declarations, tables…) -> rotframe.core, never back."""
    upward = sorted((a, b) for a, targets in import_graph().items() for b in targets
                    if b != "rotframe" and _layer(b) > _layer(a))
    assert upward == []


def test_test_ids_survive_a_second_collection():
    """mutmut collects the tests again in its forked workers: a parametrize ids= list with
    non-ASCII ids is re-escaped by pytest at every collection in one process, and a worker
    then cannot find those tests (its mutants came out "suspicious", docs/mutation-readers.md).
    The ids of the mutation run's selection are the same at a second collection."""
    import tomllib

    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, os.pardir, "scripts", "mutation.toml"), "rb") as handle:
        selection = tomllib.load(handle)["tool"]["mutmut"]["pytest_add_cli_args_test_selection"]

    class Ids:
        def __init__(self):
            self.ids = set()

        def pytest_collection_modifyitems(self, items):
            self.ids |= {item.nodeid for item in items}

    first, second = Ids(), Ids()
    root = os.path.join(here, os.pardir)
    for collector in (first, second):
        pytest.main(["-q", "--collect-only", "-p", "no:cacheprovider", "--rootdir", root,
                     *(os.path.join(root, path) for path in selection)], plugins=[collector])
    assert first.ids and first.ids == second.ids
