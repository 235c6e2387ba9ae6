"""The import structure of the backend: no circles, and every arrow runs down the pipeline.

    catalogue -> geometry -> hydrodynamics -> mooring/fenders -> waves -> motions
      -> simulation (the moored ship) -> allowable -> workability/validation -> io -> timeseries
    with settings, db, jobs, report, api and cli at the edge; the core never imports the edge.

docs/architecture.md describes each package.  The graph is read from the source (every import,
also those inside functions), one node per module file.
"""

import ast
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "backend" / "calmberth"
THIRD_PARTY_EDGE = ("fastapi", "sqlalchemy", "alembic", "starlette", "uvicorn", "redis", "reportlab", "dask", "distributed")

#: Rank of each top-level part of the package: a module may import only ranks <= its own.
#: Parts of one rank must not import each other in a circle (checked separately).
RANKS = {
    "__init__": 0, "constants": 0, "progress": 0, "logs": 0, "data": 0, "errors": 0, "textfields": 0,
    "catalogue": 1,
    "geometry": 2,
    "hydrodynamics": 3,
    "mooring": 4, "fenders": 4,
    "waves": 5, "wind": 5,
    "motions": 6,
    "simulation": 7,
    "allowable": 8,
    "workability": 9, "validation": 9,
    "io": 10,
    "timeseries": 11,
    # the edge
    "settings": 20, "db": 21, "jobs": 22, "report": 23, "api": 24, "cli": 25,
}
EDGE_RANK = 20


def _module_name(path: Path) -> str:
    rel = path.relative_to(PKG.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _modules() -> dict[str, Path]:
    return {_module_name(f): f for f in PKG.rglob("*.py")}


def _imports(name: str, path: Path, known: set[str]) -> tuple[set[str], set[str]]:
    """(calmberth modules, third-party top-level names) imported by one module."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    ours, theirs = set(), set()

    def add(target: str) -> None:
        if target.split(".")[0] != "calmberth":
            theirs.add(target.split(".")[0])
            return
        while target and target not in known:  # a name inside a module: the module
            target = target.rsplit(".", 1)[0] if "." in target else ""
        if target and target != name:
            ours.add(target)

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                add(a.name)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            for a in node.names:
                full = f"{mod}.{a.name}"
                add(full if full in known else mod)
    return ours, theirs


def _graph():
    mods = _modules()
    known = set(mods)
    return {m: _imports(m, p, known) for m, p in mods.items()}


def _part(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def test_every_part_of_the_package_has_a_rank():
    missing = sorted({_part(m) for m in _modules()} - set(RANKS))
    assert not missing, f"give these parts a place in the pipeline (RANKS): {missing}"


def test_no_import_circles():
    graph = {m: ours for m, (ours, _) in _graph().items()}
    index, low, on_stack, stack, circles = {}, {}, set(), [], []
    counter = [0]

    def visit(v):  # Tarjan's strongly connected components
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                circles.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    assert not circles, f"import circles: {circles}"


def test_every_import_runs_down_the_pipeline():
    upward = []
    for m, (ours, _) in _graph().items():
        r = RANKS.get(_part(m))
        for t in ours:
            if RANKS.get(_part(t), 99) > r:
                upward.append(f"{m} -> {t}")
    assert not upward, f"imports against the pipeline: {sorted(upward)}"


def test_core_does_not_import_outer_layers():
    offenders = []
    for m, (ours, theirs) in _graph().items():
        if RANKS[_part(m)] >= EDGE_RANK:
            continue
        offenders += [f"{m} -> {t}" for t in ours if RANKS.get(_part(t), 99) >= EDGE_RANK]
        offenders += [f"{m} -> {t}" for t in theirs if t in THIRD_PARTY_EDGE]
    assert not offenders, offenders


def test_the_checker_sees_a_circle_and_an_upward_arrow(tmp_path):
    # The rules above must be able to fail: a tiny package with a circle and an arrow up.
    global PKG
    pkg = tmp_path / "calmberth"
    (pkg / "catalogue").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "catalogue" / "__init__.py").write_text("from calmberth.simulation import x\n")
    (pkg / "simulation.py").write_text("from calmberth.catalogue import y\n")
    old, PKG = PKG, pkg
    try:
        try:
            test_no_import_circles()
        except AssertionError as e:
            assert "calmberth.catalogue" in str(e) and "calmberth.simulation" in str(e)
        else:
            raise AssertionError("the circle was not found")
        try:
            test_every_import_runs_down_the_pipeline()
        except AssertionError as e:
            assert "calmberth.catalogue -> calmberth.simulation" in str(e)
        else:
            raise AssertionError("the upward arrow was not found")
    finally:
        PKG = old


def test_core_reads_neither_the_environment_nor_settings():
    """The edge (cli, api, jobs, db, report, the validation runner's workers) passes the core what it
    needs, e.g. the cache directories; the core never looks them up itself."""
    offenders = []
    for f in PKG.rglob("*.py"):
        rel = f.relative_to(PKG)
        if RANKS[_part(_module_name(f))] >= EDGE_RANK:
            continue
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Attribute) and node.attr in ("environ", "getenv", "environb"):
                offenders.append(f"{rel}:{node.lineno}: os.{node.attr}")
            elif isinstance(node, ast.ImportFrom) and node.module == "calmberth.settings":
                offenders.append(f"{rel}:{node.lineno}: imports calmberth.settings")
            elif isinstance(node, ast.Import) and any(a.name == "calmberth.settings" for a in node.names):
                offenders.append(f"{rel}:{node.lineno}: imports calmberth.settings")
    assert not offenders, offenders


def test_one_literal_g_and_one_tonne_force_in_the_backend():
    # issue 10: "one literal g in the backend" -- the numbers, not their mention in prose
    import io
    import tokenize

    found = []
    for path in PKG.rglob("*.py"):
        if path.name == "constants.py" and path.parent == PKG:
            continue
        for tok in tokenize.generate_tokens(io.StringIO(path.read_text(encoding="utf-8")).readline):
            if tok.type == tokenize.NUMBER and tok.string in ("9.81", "9.8", "9.80665", "9806.65"):
                found.append(f"{path.relative_to(PKG)}:{tok.start[0]} {tok.string}")
    assert not found, found
