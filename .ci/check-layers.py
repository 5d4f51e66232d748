#!/usr/bin/env python3
"""Fails when the code breaks the layering that ARCHITECTURE.md describes.

1. The pure crates under crates/ depend (normally or to build, transitively) on none of the
   I/O crates below, nor on the service crate. A crate only ever used as a dev-dependency
   (crates/test-support) is not shipped and not held to this.
2. HTTP handlers (src/http/handlers/) import no other handler, and the HTTP layer reaches
   storage only through the application layer.
3. The application layer (src/app/) knows nothing of HTTP; storage (src/storage/) and the job
   queue (src/worker/) nothing of the layers above them; the metrics registry
   (src/metrics.rs), which every layer records into, knows none of them and does no I/O.
4. No two sibling modules of one crate depend on each other, directly or round a longer
   circle (see MODULE_GROUPS).
Reads `cargo metadata` and the source files; prints every violation; exits 1 if any.
"""
import json
import pathlib
import re
import subprocess
import sys

IO_CRATES = {"tokio", "sqlx", "axum", "hyper", "tower", "tower-http", "tracing-subscriber"}
ROOT = pathlib.Path(__file__).resolve().parent.parent

# (files, forbidden pattern, why)
SOURCE_RULES = [
    # A handler is a file of handlers/, or a folder whose mod.rs is the handler and whose
    # other files are its parts: a part may use its handler (`super::`), nothing reaches past
    # it (`super::super`), and no handler names another (`handlers::`).
    ("src/http/handlers/*.rs", r"\bsuper::|\bhandlers::", "a handler imports another handler module"),
    ("src/http/handlers/*/mod.rs", r"\bsuper::|\bhandlers::", "a handler imports another handler module"),
    ("src/http/handlers/*/**/*.rs", r"\bsuper::super\b|\bhandlers::",
     "a handler's part imports another handler module"),
    ("src/http/**/*.rs", r"\bcrate::storage\b", "the HTTP layer bypasses the use cases"),
    ("src/http/handlers/**/*.rs", r"\bsqlx\b", "a handler bypasses the use cases"),
    ("src/http/helpers/*.rs", r"\bsqlx\b", "an HTTP helper bypasses the use cases"),
    ("src/app/**/*.rs", r"\b(axum|hyper|tower|tower_http)\b|\bcrate::http\b|\bStatusCode\b",
     "the application layer knows HTTP"),
    ("src/storage/**/*.rs", r"\bcrate::(app|http|worker)\b", "storage knows a layer above it"),
    ("src/worker/**/*.rs", r"\bcrate::(app|http)\b", "the job queue knows a layer above it"),
    ("src/metrics.rs", r"\bcrate::|\b(axum|hyper|tower|tower_http|sqlx|tokio)\b",
     "the metrics registry knows a layer of the service or does I/O"),
]


# Folders whose modules must not depend on each other in a circle: (folder, the path that
# names it from its crate's root). A module is a file of the folder or a subfolder; it
# depends on a sibling when its code names it, as `crate::<path>::sibling` or as `super::`
# climbed up to the folder and then `sibling` (also inside `use …::{…}` lists).
MODULE_GROUPS = [
    ("src", "crate"),
    ("src/app", "crate::app"),
    ("src/http", "crate::http"),
    ("src/storage", "crate::storage"),
    ("crates/core/src", "crate"),
    ("crates/core/src/algorithms", "crate::algorithms"),
    ("crates/sim/src", "crate"),
    ("crates/formats/src", "crate"),
]
ROOT_FILES = {"mod.rs", "lib.rs", "main.rs"}


def without_comments(text):
    return "\n".join(line.split("//", 1)[0] for line in text.splitlines())


def named_after(text, prefix):
    """The first path segment after each `prefix::` (each item of a `prefix::{…}` list)."""
    names = set()
    for match in re.finditer(prefix + r"::\s*(\{|[A-Za-z_][A-Za-z0-9_]*)", text):
        if match.group(1) != "{":
            names.add(match.group(1))
            continue
        depth, item, start = 0, [], match.end()
        for char in text[start:]:
            if char == "{":
                depth += 1
            elif char == "}":
                if depth == 0:
                    break
                depth -= 1
            elif char == "," and depth == 0:
                names.update(re.findall(r"^\s*([A-Za-z_][A-Za-z0-9_]*)", "".join(item)))
                item = []
                continue
            item.append(char)
        names.update(re.findall(r"^\s*([A-Za-z_][A-Za-z0-9_]*)", "".join(item)))
    return names


def module_graph(folder, path):
    """Each module of the folder and the siblings its code names."""
    base = ROOT / folder
    modules = {p.stem: [p] for p in base.glob("*.rs") if p.name not in ROOT_FILES}
    for sub in base.iterdir():
        if sub.is_dir() and (sub / "mod.rs").exists():
            modules[sub.name] = sorted(sub.rglob("*.rs"))
    graph = {}
    for module, files in modules.items():
        depends = set()
        for file in files:
            text = without_comments(file.read_text())
            # How many `super::` climb from this file's module to the folder's.
            relative = file.relative_to(base).with_suffix("").parts
            depth = len(relative) - (1 if relative[-1] == "mod" else 0)
            depends |= named_after(text, r"\b" + r"::".join(["super"] * depth))
            depends |= named_after(text, r"\b" + re.escape(path))
        graph[module] = sorted(depends & modules.keys() - {module})
    return graph


def cycle_violations():
    violations = []
    for folder, path in MODULE_GROUPS:
        graph = module_graph(folder, path)
        state = {}  # module → "open" while on the path, "done" after

        def visit(module, trail):
            state[module] = "open"
            for sibling in graph[module]:
                if state.get(sibling) == "open":
                    circle = trail[trail.index(sibling):] + [sibling]
                    violations.append(f"{folder}: modules depend in a circle: {' -> '.join(circle)}")
                elif sibling not in state:
                    visit(sibling, trail + [sibling])
            state[module] = "done"

        for module in sorted(graph):
            if module not in state:
                visit(module, [module])
    return violations


def io_violations():
    metadata = json.loads(
        subprocess.run(
            ["cargo", "metadata", "--format-version", "1", "--locked"],
            cwd=ROOT, check=True, capture_output=True, text=True,
        ).stdout
    )
    packages = {p["id"]: p for p in metadata["packages"]}
    nodes = {n["id"]: n for n in metadata["resolve"]["nodes"]}
    root_name = "profeasm"
    crates_dir = str(ROOT / "crates")
    violations = []
    checked = []
    # How each package is depended on: a member every dependent takes as a dev-dependency
    # only (test-support) never ships, so it may use the I/O crates; the walk below never
    # enters it from a pure crate, as it follows no dev-dependency.
    kinds_of = {}
    for node in nodes.values():
        for dep in node["deps"]:
            kinds_of.setdefault(dep["pkg"], set()).update(k["kind"] for k in dep["dep_kinds"])
    for member in metadata["workspace_members"]:
        package = packages[member]
        if not package["manifest_path"].startswith(crates_dir):
            continue
        if kinds_of.get(member) == {"dev"}:
            continue
        checked.append(package["name"])
        # Walk normal and build dependencies only: dev-dependencies never ship.
        seen, stack, path_to = {member}, [member], {member: [package["name"]]}
        while stack:
            current = stack.pop()
            for dep in nodes[current]["deps"]:
                kinds = {k["kind"] for k in dep["dep_kinds"]}
                if kinds <= {"dev"} or dep["pkg"] in seen:
                    continue
                seen.add(dep["pkg"])
                stack.append(dep["pkg"])
                name = packages[dep["pkg"]]["name"]
                path_to[dep["pkg"]] = path_to[current] + [name]
                if name in IO_CRATES or name.startswith("sqlx") or name == root_name:
                    violations.append(
                        f"{package['name']} depends on {name}: {' -> '.join(path_to[dep['pkg']])}"
                    )
    return checked, violations


def source_violations():
    violations = []
    for pattern, forbidden, why in SOURCE_RULES:
        for path in sorted(ROOT.glob(pattern)):
            for number, line in enumerate(path.read_text().splitlines(), 1):
                code = line.split("//", 1)[0]
                if re.search(forbidden, code):
                    violations.append(f"{path.relative_to(ROOT)}:{number}: {why}: {line.strip()}")
    return violations


def main():
    checked, violations = io_violations()
    violations += source_violations()
    violations += cycle_violations()
    for violation in violations:
        print(f"layering: {violation}", file=sys.stderr)
    if not checked:
        print("layering: no member crates under crates/ were found", file=sys.stderr)
        return 1
    if violations:
        return 1
    print(f"layering: {', '.join(checked)} free of {', '.join(sorted(IO_CRATES))}; "
          f"handlers, use cases, storage and metrics keep to their layers; "
          f"no circle among the modules of {len(MODULE_GROUPS)} folders")
    return 0


if __name__ == "__main__":
    sys.exit(main())
