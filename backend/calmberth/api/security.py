"""Access control and hostile-input guards of the web application (docs/security.md).

One ASGI middleware, :class:`SecurityMiddleware`, in front of everything:

* **Hosts.** The ``Host`` header must name an allowed host (``settings.allowed_hosts``; by
  default the loopback names when bound to loopback), else 400: a DNS-rebinding page cannot
  talk to a CalmBerth on 127.0.0.1.
* **Token.** With ``CALMBERTH_API_TOKEN`` set, every ``/api/v1`` request (and ``/openapi.json``)
  needs ``Authorization: Bearer <token>`` or the session cookie of the sign-in page, else 401
  in the error shape; only ``/api/v1/session`` (sign in / out) is open.  The cookie is
  ``HttpOnly; SameSite=Strict`` and holds an expiry signed with a key derived from the token
  (changing the token signs everybody out).
* **Cross-site writes.** POST/PUT/PATCH/DELETE must not come from another origin (``Origin``,
  ``Sec-Fetch-Site``), 403; a body must be ``application/json`` (or multipart for the upload
  routes), else 415: an HTML form (text/plain, urlencoded) cannot change anything.
* **Bodies.** A JSON body nested deeper than :data:`MAX_JSON_DEPTH` or holding a NUL character is
  refused (422) before it is parsed by the application; a body larger than
  ``settings.max_body_bytes`` gets 413 (declared length, or counted while it streams in).
  NUL in the URL: 422.
* **Headers.** CSP without inline script (the Swagger/ReDoc pages get their inline script's hash),
  ``X-Content-Type-Options``, ``Referrer-Policy``, frame denial; ``Cache-Control: no-store`` on
  API answers; a 405 lists every method the path allows.
* Any exception that escapes the application becomes a 500 in the error shape (logged).

:func:`strict_json_numbers` (an application dependency) refuses what pydantic's lax mode would
coerce against the OpenAPI schema (``true`` or ``"0.5"`` for a number, ``1.0`` for an integer),
naming the field, so that the schema says what the server accepts.

Depends on: Starlette/FastAPI, pydantic, numpy, :mod:`calmberth.api.errors`, :mod:`calmberth.settings`.
"""

from __future__ import annotations

import base64
import hashlib
import hmac
import ipaddress
import json
import logging
import re
import time
from collections.abc import Awaitable, Callable
from http.cookies import SimpleCookie
from typing import Any

import numpy as np
from fastapi import Request
from fastapi.exceptions import RequestValidationError
from fastapi.routing import iter_route_contexts
from pydantic import TypeAdapter, ValidationError
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from calmberth.api.errors import error_body, pydantic_details
from calmberth.settings import Settings

log = logging.getLogger("calmberth.security")

API_PREFIX = "/api/v1"
SESSION_COOKIE = "calmberth_session"
#: Open without a token: signing in and out.
OPEN_PATHS = (f"{API_PREFIX}/session",)
#: Deeper JSON is refused; the study format needs 5 levels, free-form ``inputs`` a few more.
MAX_JSON_DEPTH = 64
LOOPBACK_NAMES = ("localhost", "127.0.0.1", "::1")
UNSAFE = ("POST", "PUT", "PATCH", "DELETE")

CSP = ("default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; "
       "font-src 'self' data:; connect-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self'; "
       "frame-ancestors 'none'")
#: FastAPI's Swagger UI and ReDoc pages load their scripts from a CDN and start them inline.
DOCS_CDN = "https://cdn.jsdelivr.net"
DOCS_PATHS = ("/docs", "/redoc", "/docs/oauth2-redirect")
BASE_HEADERS = [
    (b"x-content-type-options", b"nosniff"),
    (b"referrer-policy", b"no-referrer"),
    (b"x-frame-options", b"DENY"),
    (b"cross-origin-opener-policy", b"same-origin"),
    (b"permissions-policy", b"camera=(), microphone=(), geolocation=()"),
]


# ---- settings-derived decisions ----------------------------------------------------------


def is_loopback(host: str) -> bool:
    h = host.strip("[]").lower()
    if h == "localhost":
        return True
    try:
        return ipaddress.ip_address(h).is_loopback
    except ValueError:
        return False


def is_wildcard(host: str) -> bool:
    return host.strip("[]") in ("0.0.0.0", "::", "")


def allowed_hosts(settings: Settings) -> list[str]:
    """The host names the server answers to ('*' = any)."""
    if settings.allowed_hosts:
        return [h.strip("[]").lower() for h in settings.allowed_hosts]
    if is_wildcard(settings.host):
        return ["*"]
    out = list(LOOPBACK_NAMES)
    if settings.host.strip("[]").lower() not in out:
        out.append(settings.host.strip("[]").lower())
    return out


def startup_warnings(settings: Settings) -> list[str]:
    """What an operator must hear when the server starts (printed by ``calmberth serve``)."""
    out = []
    token = settings.api_token.get_secret_value() if settings.api_token else ""
    if not token and not is_loopback(settings.host):
        out.append(f"CalmBerth is bound to {settings.host} without CALMBERTH_API_TOKEN: anyone who "
                   "reaches this port can read, change and delete every study (docs/security.md)")
    if token and len(token) < 16:
        out.append("CALMBERTH_API_TOKEN is shorter than 16 characters; use a long random one "
                   "(python -c 'import secrets; print(secrets.token_urlsafe(32))')")
    if allowed_hosts(settings) == ["*"]:
        out.append("any Host header is accepted (bound to all interfaces): set CALMBERTH_ALLOWED_HOSTS "
                   "to the names the server is reached by (docs/security.md)")
    return out


# ---- the session cookie ------------------------------------------------------------------


def _key(token: str) -> bytes:
    return hashlib.sha256(b"calmberth-session-v1\0" + token.encode()).digest()


def make_session(token: str, max_age_s: int, now: float | None = None) -> str:
    """A session value: ``v1.<expiry>.<HMAC-SHA256 of it under a key derived from the token>``."""
    return make_session_at(token, int((time.time() if now is None else now) + max_age_s))


def session_expiry(token: str, value: str, now: float | None = None) -> int | None:
    """The expiry [unix s] of a valid, unexpired session value, else None."""
    parts = value.split(".")
    if len(parts) != 3 or parts[0] != "v1" or not parts[1].isdigit():
        return None
    expected = make_session_at(token, int(parts[1]))
    if not hmac.compare_digest(expected.encode(), value.encode()):
        return None
    expiry = int(parts[1])
    return expiry if expiry > (time.time() if now is None else now) else None


def make_session_at(token: str, expiry: int) -> str:
    mac = hmac.new(_key(token), f"v1.{expiry}".encode(), hashlib.sha256).digest()
    return f"v1.{expiry}.{base64.urlsafe_b64encode(mac).decode().rstrip('=')}"


def bearer_ok(token: str, header: str | None) -> bool:
    if not header:
        return False
    scheme, _, value = header.partition(" ")
    return scheme.lower() == "bearer" and hmac.compare_digest(value.strip().encode(), token.encode())


def cookie_value(headers: dict[str, str], name: str = SESSION_COOKIE) -> str | None:
    raw = headers.get("cookie")
    if not raw:
        return None
    c: SimpleCookie = SimpleCookie()
    try:
        c.load(raw)
    except Exception:  # noqa: BLE001 - a malformed cookie header is no session
        return None
    m = c.get(name)
    return m.value if m is not None else None


def request_is_https(scope: Scope, headers: dict[str, str], settings: Settings) -> bool:
    if scope.get("scheme") == "https":
        return True
    client = (scope.get("client") or ("", 0))[0]
    return client in settings.trusted_proxies and headers.get("x-forwarded-proto", "").lower() == "https"


# ---- JSON bodies -------------------------------------------------------------------------

_JSON_STRING = re.compile(rb'"[^"\\]*(?:\\.[^"\\]*)*"', re.S)


def json_depth(raw: bytes) -> int:
    """Deepest nesting of arrays/objects in a JSON text (strings skipped)."""
    stripped = _JSON_STRING.sub(b'""', raw)
    a = np.frombuffer(stripped, dtype=np.uint8)
    if a.size == 0:
        return 0
    steps = (a == 0x5B).astype(np.int32) + (a == 0x7B) - (a == 0x5D) - (a == 0x7D)
    return int(np.cumsum(steps).max())


def find_nul(x: Any, path: tuple[Any, ...] = ()) -> tuple[Any, ...] | None:
    """The location of the first string or key holding a NUL character."""
    if isinstance(x, str):
        return path if "\x00" in x else None
    if isinstance(x, dict):
        for k, v in x.items():
            if "\x00" in k:
                return (*path, k.replace("\x00", "\\u0000"))
            if (r := find_nul(v, (*path, k))) is not None:
                return r
    elif isinstance(x, list):
        for i, v in enumerate(x):
            if (r := find_nul(v, (*path, i))) is not None:
                return r
    return None


def _is_json(content_type: str) -> bool:
    mt = content_type.split(";")[0].strip().lower()
    return mt == "application/json" or (mt.startswith("application/") and mt.endswith("+json"))


_ADAPTERS: dict[int, TypeAdapter[Any] | None] = {}


def _adapter(route: Any) -> TypeAdapter[Any] | None:
    key = id(route)
    if key not in _ADAPTERS:
        field = getattr(route, "body_field", None)
        ann = getattr(getattr(field, "field_info", None), "annotation", None)
        try:
            _ADAPTERS[key] = TypeAdapter(ann) if ann is not None else None
        except Exception:  # noqa: BLE001 - e.g. a form model: not checked here
            _ADAPTERS[key] = None
    return _ADAPTERS[key]


async def strict_json_numbers(request: Request) -> None:
    """Refuse a JSON body that only passes through pydantic's lax coercions (see module doc).

    Runs after FastAPI has read the body; when the lax validation fails too, FastAPI reports it.
    """
    if request.method not in ("POST", "PUT", "PATCH") or not _is_json(request.headers.get("content-type", "")):
        return
    adapter = _adapter(request.scope.get("route"))
    if adapter is None:
        return
    raw = await request.body()
    if not raw.strip() or b"NaN" in raw or b"Infinity" in raw:  # NaN: StrictJSONRoute names it
        return
    try:
        adapter.validate_json(raw, strict=True)
        return
    except ValidationError as strict_error:
        try:
            adapter.validate_python(json.loads(raw))
        except Exception:  # noqa: BLE001 - invalid anyway: FastAPI's own message
            return
        errs = []
        for e in strict_error.errors(include_url=False):
            e = dict(e)
            typ = e.get("type", "")
            if typ in ("float_type", "int_type", "int_from_float", "bool_type", "string_type", "decimal_type"):
                want = {"float_type": "a number", "decimal_type": "a number", "int_type": "an integer",
                        "int_from_float": "an integer", "bool_type": "true or false",
                        "string_type": "a string"}[typ]
                e["msg"] = f"must be {want} (got {json.dumps(e.get('input'))[:40]})"
            errs.append({**e, "loc": ("body", *e.get("loc", ()))})
        raise RequestValidationError(errs)


# ---- the middleware ----------------------------------------------------------------------


def _headers(scope: Scope) -> dict[str, str]:
    out: dict[str, str] = {}
    for k, v in scope.get("headers", []):
        out[k.decode("latin-1").lower()] = v.decode("latin-1")
    return out


def _host_name(host_header: str) -> str:
    h = host_header.strip().lower()
    if h.startswith("["):
        return h[1:h.find("]")] if "]" in h else h
    return h.rsplit(":", 1)[0] if h.count(":") == 1 else h


def _netloc(origin: str) -> str | None:
    m = re.match(r"^[a-z][a-z0-9+.-]*://([^/?#]+)", origin.strip().lower())
    if not m:
        return None
    netloc = m.group(1)
    if netloc.endswith(":80") and origin.lower().startswith("http://"):
        netloc = netloc[:-3]
    if netloc.endswith(":443") and origin.lower().startswith("https://"):
        netloc = netloc[:-4]
    return netloc


_METHODS = ("GET", "POST", "PUT", "PATCH", "DELETE")


def api_route_methods(fastapi_app: Any) -> list[tuple[str, re.Pattern[str], int, set[str]]]:
    """(path template, its pattern, its number of literal segments, its methods) of every route
    under the API prefix, the methods of routes sharing a template merged.  The routes of
    included routers are walked as FastAPI's own OpenAPI document walks them."""
    by_template: dict[str, set[str]] = {}
    for r in iter_route_contexts(fastapi_app.routes):
        path, methods = r.path_format, r.methods
        if isinstance(path, str) and path.startswith(API_PREFIX) and methods:
            by_template.setdefault(path, set()).update(m for m in methods if m in _METHODS)
    out = []
    for template, ms in by_template.items():
        rx = re.compile("^" + re.sub(r"\\\{[^}]+\\\}", "[^/]+", re.escape(template)) + "$")
        literal = sum(1 for seg in template.split("/") if seg and not seg.startswith("{"))
        out.append((template, rx, literal, ms))
    return out


class SecurityMiddleware:
    """See the module docstring.  ``fastapi_app`` gives the routes (for a correct ``Allow``)."""

    def __init__(self, app: ASGIApp, settings: Settings, fastapi_app: Any = None) -> None:
        self.app = app
        self.settings = settings
        self.fastapi_app = fastapi_app
        self.hosts = allowed_hosts(settings)
        self.token = settings.api_token.get_secret_value() if settings.api_token else ""
        self.max_body = settings.max_body_bytes
        self._paths: list[tuple[re.Pattern[str], int, set[str]]] | None = None

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "lifespan":
            # Walk the routes at startup, before the server takes a request: the walk builds every
            # route's state (0.25 s here, 2.7 s on a loaded CI machine) and, left to the first API
            # request, would stall the event loop and every request behind it.
            self._route_table()
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = _headers(scope)
        path: str = scope.get("path", "")
        method: str = scope.get("method", "GET")
        is_api = path == "/openapi.json" or path.startswith(API_PREFIX)
        send = self._wrap_send(scope, send, is_api, path)

        problem = self._check(scope, headers, path, method, is_api)
        if problem is None and self._declared_length(headers) > self.max_body:
            problem = (413, "payload_too_large", f"the request body is larger than {self.max_body} bytes", "body")
        if problem is not None:
            await self._error(send, *problem)
            return
        if is_api and method in ("POST", "PUT", "PATCH") and _is_json(headers.get("content-type", "")):
            body = await self._read(receive, headers)
            if body is None:
                await self._error(send, 413, "payload_too_large",
                                  f"the request body is larger than {self.max_body} bytes", "body")
                return
            problem = self._check_json(body)
            if problem is not None:
                await self._error(send, *problem)
                return
            receive = _replay(body, receive)
        elif method in ("POST", "PUT", "PATCH", "DELETE"):
            receive, send = self._limit(scope, receive, send)
        try:
            await self.app(scope, receive, send)
        except Exception:
            if scope.get("calmberth.too_large"):
                return  # answered 413; the application saw the client go away
            log.exception("unhandled error in %s %s", method, path)
            if not scope.get("calmberth.response_started"):
                await self._error(send, 500, "internal_error",
                                  "internal error: the server logged it; nothing of the request may have been saved")
            else:  # pragma: no cover - the body was already on its way
                raise

    # ---- checks -----------------------------------------------------------------------

    def _check(self, scope: Scope, headers: dict[str, str], path: str, method: str,
               is_api: bool) -> tuple[Any, ...] | None:
        host = _host_name(headers.get("host", ""))
        if self.hosts != ["*"] and host not in self.hosts:
            shown = host[:100] or "(none)"
            return 400, "bad_request", f"host {shown!r} is not served here (CALMBERTH_ALLOWED_HOSTS)", "header.host"
        if "\x00" in path or b"%00" in scope.get("query_string", b"") or b"\x00" in scope.get("query_string", b""):
            return 422, "validation_error", "NUL characters are not allowed in the URL", "path"
        if not is_api:
            return None
        if path.startswith(API_PREFIX) and method not in ("OPTIONS",):
            allowed = self._allowed_methods(scope)
            if allowed is not None and method not in allowed:  # else a mount or a parameter route answers 404
                return 405, "bad_request", f"method {method} is not allowed here (allowed: {', '.join(allowed)})", None, \
                    {"allow": ", ".join(allowed)}
        if self.token and not path.startswith(OPEN_PATHS):
            cookie = cookie_value(headers)
            if not (bearer_ok(self.token, headers.get("authorization"))
                    or (cookie is not None and session_expiry(self.token, cookie) is not None)):
                return (401, "unauthorized", "sign in first: send 'Authorization: Bearer <token>' or sign in at /signin",
                        "header.authorization", {"www-authenticate": 'Bearer realm="CalmBerth"'})
        if method in UNSAFE:
            origin = headers.get("origin")
            if origin is not None and _netloc(origin) != headers.get("host", "").strip().lower():
                return 403, "forbidden", f"cross-origin request from {origin[:100]!r} refused", "header.origin"
            if headers.get("sec-fetch-site", "") == "cross-site":
                return 403, "forbidden", "cross-site request refused", "header.sec-fetch-site"
            ctype = headers.get("content-type", "")
            has_body = headers.get("content-length", "0") not in ("", "0") or "transfer-encoding" in headers
            if ctype or has_body:
                mt = ctype.split(";")[0].strip().lower()
                if not (_is_json(ctype) or mt == "multipart/form-data"):
                    return (415, "unsupported_media_type",
                            f"content type {mt or '(none)'!r} is not accepted: send application/json "
                            "(multipart/form-data for file uploads)", "header.content-type")
        return None

    def _check_json(self, body: bytes) -> tuple[Any, ...] | None:
        if not body:
            return None
        depth = json_depth(body)
        if depth > MAX_JSON_DEPTH:
            return 422, "validation_error", f"the JSON body is nested {depth} levels deep; at most {MAX_JSON_DEPTH}", "body"
        if b"\\u0000" in body:
            try:
                data = json.loads(body)
            except ValueError:
                return None  # malformed: FastAPI reports it
            loc = find_nul(data)
            if loc is not None:
                field = ".".join(["body", *map(str, loc)])
                return 422, "validation_error", f"{field}: NUL characters are not allowed in text", field
        return None

    def _limit(self, scope: Scope, receive: Receive, send: Send) -> tuple[Receive, Send]:
        """Count a streamed body (e.g. a chunked upload): past the limit answer 413 and let the
        application see a disconnect; whatever it sends afterwards is dropped."""
        state = {"size": 0, "over": False, "started": False}

        async def limited_receive() -> Message:
            msg = await receive()
            if msg["type"] == "http.request" and not state["over"]:
                state["size"] += len(msg.get("body", b""))
                if state["size"] > self.max_body:
                    state["over"] = True
                    if not state["started"]:
                        state["started"] = True
                        scope["calmberth.too_large"] = True
                        await self._error(send, 413, "payload_too_large",
                                          f"the request body is larger than {self.max_body} bytes", "body")
                    return {"type": "http.disconnect"}
            return msg

        async def limited_send(message: Message) -> None:
            if state["over"]:
                return
            if message["type"] == "http.response.start":
                state["started"] = True
            await send(message)

        return limited_receive, limited_send

    @staticmethod
    def _declared_length(headers: dict[str, str]) -> int:
        try:
            return int(headers.get("content-length", "0") or 0)
        except ValueError:
            return 0

    async def _read(self, receive: Receive, headers: dict[str, str]) -> bytes | None:
        if self._declared_length(headers) > self.max_body:
            return None
        chunks, size = [], 0
        while True:
            msg = await receive()
            if msg["type"] != "http.request":
                break
            chunk = msg.get("body", b"")
            size += len(chunk)
            if size > self.max_body:
                return None
            chunks.append(chunk)
            if not msg.get("more_body"):
                break
        return b"".join(chunks)

    # ---- answers ------------------------------------------------------------------------

    async def _error(self, send: Send, status: int, code: str, message: str, field: str | None = None,
                     extra: dict[str, str] | None = None) -> None:
        details = [{"field": field, "problem": message}] if field else []
        body = json.dumps(error_body(code, message, details)).encode()
        hdrs = [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]
        hdrs += [(k.encode(), v.encode()) for k, v in (extra or {}).items()]
        await send({"type": "http.response.start", "status": status, "headers": hdrs})
        await send({"type": "http.response.body", "body": body})

    def _route_table(self) -> list[tuple[re.Pattern[str], int, set[str]]]:
        """The API routes' patterns and methods, read once (at startup when the server runs the
        lifespan; else at the first request that needs them)."""
        if self._paths is None:
            self._paths = ([] if self.fastapi_app is None else
                           [(rx, literal, ms) for _, rx, literal, ms in api_route_methods(self.fastapi_app)])
        return self._paths

    def _allowed_methods(self, scope: Scope) -> list[str] | None:
        """The methods the application's API routes give for the request's path (None: no such
        path).

        A literal segment beats a parameter, as in the routing: ``/allowable-tables/import`` is
        the import (POST), not ``/allowable-tables/{table_id}``.  Read from the routes, not from
        the OpenAPI document (the same paths and methods, tests/security): building that document
        takes over a second and would stall the event loop on the first API request; the routes
        are read at startup (``_route_table``)."""
        path = scope.get("path", "")
        found = [(lit, ms) for rx, lit, ms in self._route_table() if rx.match(path)]
        if not found:
            return None
        best = max(lit for lit, _ in found)
        methods: set[str] = set().union(*(ms for lit, ms in found if lit == best))
        if "GET" in methods:
            methods.add("HEAD")
        return sorted(methods)

    def _wrap_send(self, scope: Scope, send: Send, is_api: bool, path: str) -> Send:
        docs = path in DOCS_PATHS
        state: dict[str, Any] = {"start": None}

        async def wrapped(message: Message) -> None:
            if message["type"] == "http.response.start":
                scope["calmberth.response_started"] = True
                hdrs = [(k, v) for k, v in message.get("headers", []) if k.lower() not in
                        {b"x-frame-options", b"content-security-policy", b"x-content-type-options"}]
                hdrs += BASE_HEADERS
                if message["status"] == 405:
                    allow = ", ".join(self._allowed_methods(scope) or [])
                    hdrs = [(k, v) for k, v in hdrs if k.lower() != b"allow"] + [(b"allow", allow.encode())]
                if is_api:
                    hdrs.append((b"cache-control", b"no-store"))
                if docs:  # the CSP needs the page's inline script hashes: hold the start
                    state["start"] = {**message, "headers": hdrs}
                    state["body"] = b""
                    return
                hdrs.append((b"content-security-policy", CSP.encode()))
                await send({**message, "headers": hdrs})
                return
            if docs and message["type"] == "http.response.body" and state["start"] is not None:
                state["body"] += message.get("body", b"")
                if message.get("more_body"):
                    return
                start = state["start"]
                start["headers"] = start["headers"] + [(b"content-security-policy", _docs_csp(state["body"]).encode())]
                state["start"] = None
                await send(start)
                await send({"type": "http.response.body", "body": state["body"]})
                return
            await send(message)

        return wrapped


def _docs_csp(html: bytes) -> str:
    hashes = []
    for m in re.finditer(rb"<script(?![^>]*\bsrc=)[^>]*>(.*?)</script>", html, re.S | re.I):
        digest = base64.b64encode(hashlib.sha256(m.group(1)).digest()).decode()
        hashes.append(f"'sha256-{digest}'")
    return (f"default-src 'self'; script-src 'self' {DOCS_CDN} {' '.join(hashes)}; "
            f"style-src 'self' 'unsafe-inline' {DOCS_CDN}; img-src 'self' data: https://fastapi.tiangolo.com; "
            f"worker-src 'self' blob:; connect-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'")


def _replay(body: bytes, receive: Receive) -> Callable[[], Awaitable[Message]]:
    done = False

    async def replay() -> Message:
        nonlocal done
        if not done:
            done = True
            return {"type": "http.request", "body": body, "more_body": False}
        return await receive()

    return replay
