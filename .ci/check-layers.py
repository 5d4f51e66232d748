#!/usr/bin/env python3
"""Fails when the code breaks the layering that ARCHITECTURE.md describes.

1. The pure crates under crates/ depend (normally or to build, transitively) on none of the
   I/O crates below, nor on the service crate.
2. HTTP handlers (src/http/handlers/) import no other handler, and the HTTP layer reaches
   storage only through the application layer.
3. The application layer (src/app/) knows nothing of HTTP; storage (src/storage/) and the job
   queue (src/worker.rs) nothing of the layers above them; the metrics registry
   (src/metrics.rs), which every layer records into, knows none of them and does no I/O.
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
    ("src/worker.rs", r"\bcrate::(app|http)\b", "the job queue knows a layer above it"),
    ("src/metrics.rs", r"\bcrate::|\b(axum|hyper|tower|tower_http|sqlx|tokio)\b",
     "the metrics registry knows a layer of the service or does I/O"),
]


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
    for member in metadata["workspace_members"]:
        package = packages[member]
        if not package["manifest_path"].startswith(crates_dir):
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
    for violation in violations:
        print(f"layering: {violation}", file=sys.stderr)
    if not checked:
        print("layering: no member crates under crates/ were found", file=sys.stderr)
        return 1
    if violations:
        return 1
    print(f"layering: {', '.join(checked)} free of {', '.join(sorted(IO_CRATES))}; "
          f"handlers, use cases, storage and metrics keep to their layers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
