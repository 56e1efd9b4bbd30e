"""What a page load cost and where it went, from the browser's DevTools network log, without a
browser: the requests, the bytes on the wire, any request leaving 127.0.0.1, answers >= 400,
failed loads."""
from __future__ import annotations

from dataclasses import dataclass, field
from urllib.parse import urlsplit

MB = 1_000_000
LOCAL_HOSTS = ("127.0.0.1",)


def is_remote(url: str) -> bool:
    """Whether ``url`` points to a host other than the site's server (a scheme-relative
    ``//host/...`` included)."""
    u = url.strip().lower()
    if u.startswith("//"):
        return True
    parts = urlsplit(u)
    return parts.scheme in ("http", "https", "ws", "wss", "ftp") and parts.hostname not in LOCAL_HOSTS


@dataclass
class NetStats:
    requests: int = 0
    bytes: int = 0
    outside: list[str] = field(default_factory=list)
    bad_status: list[tuple[str, int]] = field(default_factory=list)
    failed: list[tuple[str, str]] = field(default_factory=list)
    largest: list[tuple[int, str]] = field(default_factory=list)
    urls: list[str] = field(default_factory=list)  # every request, in order
    loads: list[tuple[str, int]] = field(default_factory=list)  # (url, bytes), as they finished


def _host(url: str) -> str | None:
    try:
        return urlsplit(url).hostname
    except ValueError:
        return None


def network_summary(events, local_hosts=LOCAL_HOSTS) -> NetStats:
    """What a page load cost, from DevTools ``Network.*`` events (dicts with ``method`` and
    ``params``, as the performance log holds them): the requests sent (``data:``/``blob:``
    urls are not requests), the bytes received on the wire (``encodedDataLength`` of each
    finished load: headers and body as transferred), the requests to any other host, the
    answers >= 400 and the failed loads (a load the page itself cancelled is not a failure)."""
    stats = NetStats()
    urls: dict[str, str] = {}
    sizes: dict[str, int] = {}
    for ev in events:
        method, params = ev.get("method"), ev.get("params", {})
        if method == "Network.requestWillBeSent":
            url = params.get("request", {}).get("url", "")
            if url.startswith(("data:", "blob:", "about:", "chrome", "devtools:")):
                continue
            rid = params.get("requestId")
            if rid in urls and params.get("redirectResponse") is None:
                continue  # the same request reported again
            urls[rid] = url
            stats.requests += 1
            stats.urls.append(url)
            if _host(url) not in local_hosts:
                stats.outside.append(url)
        elif method == "Network.responseReceived":
            rid = params.get("requestId")
            status = int(params.get("response", {}).get("status", 0))
            if rid in urls and status >= 400:
                stats.bad_status.append((urls[rid], status))
        elif method == "Network.loadingFinished":
            rid = params.get("requestId")
            if rid in urls:
                n = int(params.get("encodedDataLength", 0))
                sizes[rid] = sizes.get(rid, 0) + n
                stats.bytes += n
                stats.loads.append((urls[rid], n))
        elif method == "Network.loadingFailed":
            rid = params.get("requestId")
            if rid in urls and not params.get("canceled"):
                stats.failed.append((urls[rid], params.get("errorText", "")))
    stats.largest = sorted(((n, urls[r]) for r, n in sizes.items()), reverse=True)[:3]
    return stats
