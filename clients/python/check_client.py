"""Checks a Python client generated from openapi/openapi.json by openapi-python-client.

    python check_client.py GENERATED_DIR BASE_URL

GENERATED_DIR holds the package `seafast_client` (generated with --meta none; see
scripts/check-clients.sh), BASE_URL is a running server, e.g. http://127.0.0.1:18080.

1. One module per operation: each operationId of the document gives its own module under
   seafast_client/api/<tag>/, named after the operationId, that sends that operation's method to
   that operation's path (three POSTs sharing the id `create` gave one module `create` and two
   numbered copies, and Swagger's Execute sent every body to one endpoint).
2. The generated client, not hand-written HTTP, posts every example body of openapi/examples/ to
   its endpoint: the request model must carry the body unchanged (from_dict then to_dict), the
   answer must be a 200 parsed into the operation's response model, and parsing then re-serialising
   the answer must give the server's JSON back with no field the document does not describe.
"""

from __future__ import annotations

import importlib
import json
import math
import os
import pkgutil
import re
import sys
import time
import typing
from pathlib import Path

from openapi_python_client.strings import ClassName, snake_case

ROOT = Path(__file__).resolve().parents[2]
DOCUMENT = Path(os.environ.get("SEAFAST_OPENAPI", ROOT / "openapi" / "openapi.json"))
EXAMPLES = ROOT / "openapi" / "examples"
PACKAGE = "seafast_client"

# Each example body and the endpoint it is for (POST).
CALLS = [
    ("/v1/analyses", "paper-21000teu.json"),
    ("/v1/analyses", "css-annex13.json"),
    ("/v1/analyses", "noble-denton.json"),
    ("/v1/analyses", "dnv-rules.json"),
    ("/v1/analyses", "elastic-securing.json"),
    ("/v1/accelerations", "accelerations.json"),
    ("/v1/accelerations", "spectral-accelerations.json"),
    ("/v1/limits", "limits.json"),
    ("/v1/motion-statistics", "motion-statistics.json"),
    ("/v1/motion-statistics", "motion-statistics-table.json"),
]
# Operations the API must have, whatever else the document grows.
REQUIRED_MODULES = {
    "create_analysis",
    "create_accelerations",
    "create_limits",
    "create_motion_statistics",
    "get_rule_sets",
    "get_health",
}

failures: list[str] = []


def fail(message: str) -> None:
    failures.append(message)
    print(f"python: FAIL {message}")


def operations(document: dict) -> dict[str, tuple[str, str, dict]]:
    """operationId -> (method, path, operation object)."""
    found: dict[str, tuple[str, str, dict]] = {}
    for path, item in document["paths"].items():
        for method, operation in item.items():
            if method in {"get", "put", "post", "delete", "options", "head", "patch", "trace"}:
                operation_id = operation.get("operationId")
                if not operation_id:
                    fail(f"{method.upper()} {path} has no operationId")
                    continue
                if operation_id in found:
                    other = found[operation_id]
                    fail(f"operationId {operation_id} is used by {other[0].upper()} {other[1]} and {method.upper()} {path}")
                found[operation_id] = (method, path, operation)
    return found


def generated_modules(package_dir: Path) -> dict[str, tuple[str, str, str]]:
    """module name -> (dotted module, method, url) for every endpoint module generated."""
    found: dict[str, tuple[str, str, str]] = {}
    api = package_dir / "api"
    for tag in sorted(p for p in api.iterdir() if p.is_dir()):
        for info in pkgutil.iter_modules([str(tag)]):
            text = (tag / f"{info.name}.py").read_text()
            method = re.search(r'"method":\s*"(\w+)"', text)
            url = re.search(r'"url":\s*f?"([^"]+)"', text)
            dotted = f"{PACKAGE}.api.{tag.name}.{info.name}"
            if info.name in found:
                fail(f"module {info.name} is generated twice ({found[info.name][0]}, {dotted})")
            found[info.name] = (dotted, method.group(1) if method else "?", url.group(1) if url else "?")
    return found


def check_modules(ops: dict[str, tuple[str, str, dict]], package_dir: Path) -> dict[str, str]:
    """Returns operationId -> dotted module."""
    modules = generated_modules(package_dir)
    by_operation: dict[str, str] = {}
    for operation_id, (method, path, _) in sorted(ops.items()):
        name = snake_case(operation_id)
        if name not in modules:
            fail(f"operation {operation_id} ({method.upper()} {path}) has no module {name}")
            continue
        dotted, got_method, got_url = modules[name]
        if (got_method, got_url) != (method, path):
            fail(f"module {name} sends {got_method.upper()} {got_url}, operation {operation_id} is {method.upper()} {path}")
            continue
        by_operation[operation_id] = dotted
        print(f"python: module {dotted} -> {method.upper()} {path}")
    expected = {snake_case(o) for o in ops}
    for extra in sorted(set(modules) - expected):
        fail(f"module {modules[extra][0]} matches no operationId of the document (a duplicated id?)")
    for missing in sorted(REQUIRED_MODULES - set(modules)):
        fail(f"no module {missing}")
    if len(modules) != len(ops):
        fail(f"{len(modules)} endpoint modules for {len(ops)} operations")
    return by_operation


def json_ref_name(content: dict) -> str:
    ref = content["application/json"]["schema"]["$ref"]
    return ref.rsplit("/", 1)[1]


def undocumented(value: object, where: str = "") -> list[str]:
    """JSON pointers of fields the generated models kept as additional_properties.

    A model with named fields keeps there what its schema does not name; a model with none is a
    map (`additionalProperties: {schema}`, e.g. FieldDescriptionOutput.parameters), whose entries
    are documented as such.
    """
    found: list[str] = []
    if hasattr(value, "__attrs_attrs__"):
        named = [f.name for f in value.__attrs_attrs__ if f.name != "additional_properties"]  # type: ignore[attr-defined]
        extra = getattr(value, "additional_properties", None)
        if named and isinstance(extra, dict):
            found += [f"{where}/{key}" for key in extra]
        for name in named:
            found += undocumented(getattr(value, name), f"{where}/{name}")
    elif isinstance(value, list):
        for i, item in enumerate(value):
            found += undocumented(item, f"{where}/{i}")
    return found


def same_json(a: object, b: object, where: str = "") -> str | None:
    """The first pointer where a and b differ (numbers compared as floats), else None."""
    if isinstance(a, bool) or isinstance(b, bool):
        return None if a is b else where or "/"
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return None if math.isclose(a, b, rel_tol=1e-12, abs_tol=0.0) or a == b else where or "/"
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            if key not in a or key not in b:
                return f"{where}/{key} ({'missing' if key not in a else 'added'} after the round trip)"
            diff = same_json(a[key], b[key], f"{where}/{key}")
            if diff:
                return diff
        return None
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"{where} (length {len(b)} became {len(a)})"
        for i, (x, y) in enumerate(zip(a, b)):
            diff = same_json(x, y, f"{where}/{i}")
            if diff:
                return diff
        return None
    return None if a == b else where or "/"


def check_call(client: object, ops: dict, dotted: dict[str, str], path: str, example: str) -> None:
    label = f"POST {path} {example}"
    matches = [(i, o) for i, (m, p, o) in ops.items() if (m, p) == ("post", path)]
    if not matches:
        fail(f"{label}: the document has no such operation")
        return
    operation_id, operation = matches[0]
    if operation_id not in dotted:
        fail(f"{label}: no module for its operation {operation_id}")
        return
    module = importlib.import_module(dotted[operation_id])
    models = importlib.import_module(f"{PACKAGE}.models")
    body = json.loads((EXAMPLES / example).read_text())

    request_class = getattr(models, ClassName(json_ref_name(operation["requestBody"]["content"]), ""))
    if typing.get_type_hints(module.sync_detailed).get("body") is not request_class:
        fail(f"{label}: {module.__name__}.sync_detailed does not take a {request_class.__name__}")
        return
    request = request_class.from_dict(body)
    diff = same_json(request.to_dict(), body)
    if diff:
        fail(f"{label}: the generated {request_class.__name__} does not carry the example unchanged, at {diff}")
        return

    started = time.monotonic()
    response = module.sync_detailed(client=client, body=request)
    elapsed = time.monotonic() - started
    if response.status_code != 200:
        fail(f"{label}: status {int(response.status_code)}: {response.content[:500]!r}")
        return
    response_name = ClassName(json_ref_name(operation["responses"]["200"]["content"]), "")
    parsed = response.parsed
    if type(parsed).__name__ != response_name:
        fail(f"{label}: parsed as {type(parsed).__name__}, not {response_name}")
        return
    extra = undocumented(parsed)
    if extra:
        fail(f"{label}: {len(extra)} response field(s) the document does not describe, e.g. {', '.join(extra[:5])}")
        return
    diff = same_json(parsed.to_dict(), json.loads(response.content))
    if diff:
        fail(f"{label}: {response_name} does not give the server's JSON back, at {diff}")
        return

    # One summary item (analyses) or result (limits) per cargo item; some rows (accelerations:
    # fields and spectral statistics); the twelve values (motion statistics).
    def listed(name: str) -> list:
        value = getattr(parsed, name, None)
        return value if isinstance(value, list) else []

    if path == "/v1/motion-statistics":
        field, want = "motion statistics", 12
        statistics = parsed.motion_statistics.to_dict()
        got = len(statistics["amplitudes"]) + len(statistics["accelerations"])
    elif path == "/v1/accelerations":
        field, want = "rows", None
        got = len(listed("results")) + len(listed("spectral"))
    else:
        field = "summary" if path == "/v1/analyses" else "results"
        want = len(body["cargo"])
        got = len(listed(field))
    if got == 0 or (want is not None and got != want):
        fail(f"{label}: {got} {field} for {want if want is not None else 'some'} expected")
        return
    print(f"python: ok {label} -> 200 {response_name} ({got} {field}, {elapsed:.2f} s)")


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    generated, base_url = Path(sys.argv[1]).resolve(), sys.argv[2]
    document = json.loads(DOCUMENT.read_text())
    sys.path.insert(0, str(generated))
    package_dir = generated / PACKAGE

    ops = operations(document)
    dotted = check_modules(ops, package_dir)
    client_module = importlib.import_module(PACKAGE)
    client = client_module.Client(base_url=base_url, raise_on_unexpected_status=True, timeout=60.0)
    with client:
        for path, example in CALLS:
            try:
                check_call(client, ops, dotted, path, example)
            except KeyError as e:  # from_dict of a generated model: a required field is absent
                fail(f"POST {path} {example}: the field {e} that the document requires is absent")
            except Exception as e:  # any other parse error in a generated model is a finding too
                fail(f"POST {path} {example}: {type(e).__name__}: {e}")
    if failures:
        print(f"python: {len(failures)} check(s) failed")
        return 1
    print("python: generated client checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
